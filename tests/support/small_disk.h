// A filesystem of a few kilobytes (or a read-only one) mounted for a test: the real full disk
// and read-only folder that a user's scratch space becomes. Mounting needs root (CAP_SYS_ADMIN);
// where it is refused, the tests that need one are skipped and say why.
#pragma once

#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

namespace corridor::testing {

/// A tmpfs of `kib` KiB at `dir` (created), read-only if asked, unmounted when it goes.
class SmallDisk {
 public:
  SmallDisk(const std::filesystem::path& dir, int kib, bool read_only = false) : dir_(dir) {
    std::filesystem::create_directories(dir_);
    const std::string size = "size=" + std::to_string(kib) + "k";
    const unsigned long flags = read_only ? MS_RDONLY : 0;
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", flags, size.c_str()) == 0) {
      mounted_ = true;
    } else {
      refusal_ = std::string("mounting a tmpfs was refused: ") + std::strerror(errno);
    }
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;

  /// Whether the disk is there; refusal() says why not.
  [[nodiscard]] bool mounted() const { return mounted_; }
  [[nodiscard]] const std::string& refusal() const { return refusal_; }

  /// Gives the disk `kib` KiB, keeping its files: "space was freed".
  [[nodiscard]] bool grow(int kib) {
    const std::string size = "size=" + std::to_string(kib) + "k";
    return ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT, size.c_str()) == 0;
  }

 private:
  std::filesystem::path dir_;
  bool mounted_ = false;
  std::string refusal_;
};

}  // namespace corridor::testing
