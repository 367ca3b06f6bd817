#pragma once

#include <sys/types.h>

#include <string>
#include <string_view>

namespace corridor::sim::io {

/// A file of newline-ended records that grows one record at a time, such as a study's journal of
/// finished trials: every record is whole in the file or absent, whatever fails and whenever.
class LineJournal {
 public:
  /// Opens `path`, creating it. With `keep`, appends after its records, first cutting off a last
  /// record left without its newline by a killed writer; otherwise empties it. Throws IoError.
  LineJournal(std::string path, bool keep);
  ~LineJournal();
  LineJournal(LineJournal&& other) noexcept;
  LineJournal& operator=(LineJournal&& other) noexcept;
  LineJournal(const LineJournal&) = delete;
  LineJournal& operator=(const LineJournal&) = delete;

  /// Appends `record`, which ends with '\n'. When the system refuses, cuts the file back to its
  /// records before the call and throws IoError naming the file and the reason; if even that
  /// fails, every later append throws too.
  void append(std::string_view record);

  /// Closes the file. Throws IoError when the system reports a failure on closing.
  void close();

  /// The file.
  [[nodiscard]] const std::string& path() const { return path_; }
  /// Whether opening it cut off a last record without its newline.
  [[nodiscard]] bool cutTornRecord() const { return cut_torn_record_; }

 private:
  std::string path_;
  int fd_ = -1;
  off_t size_ = 0;       ///< the bytes of whole records
  bool broken_ = false;  ///< a failed append's bytes could not be cut off
  bool cut_torn_record_ = false;
};

}  // namespace corridor::sim::io
