#!/usr/bin/env bash
# The dependency rule of DESIGN.md, one line per target: the project folders each may include.
# nav/ and sensors/ include no simulator, YAML or GL header; each sim/ folder includes only the
# folders below it (sim/CMakeLists.txt draws the same graph), python/ only the simulator (and only
# tools/ includes python/); Bullet, yaml-cpp, Embree and GL stay inside the folders that link
# them, and out of every public header but Bullet's own bridge.
set -u
cd "$1"
status=0
report() {
  if [ -n "$2" ]; then
    echo "dependency rule broken: $1"
    echo "$2"
    status=1
  fi
}
# folder: the project folders its files may include (besides itself)
allowed=(
  "nav:"
  "sensors:nav"
  "sim/geometry:"
  "sim/spec:sim/geometry nav sensors"
  "sim/physics:sim/spec sim/geometry nav"
  "sim/casting:sim/physics sim/spec sim/geometry sensors nav"
  "sim/io:nav"
  "sim/experiment:sim/casting sim/physics sim/spec sim/io sim/geometry sensors nav"
  "sim/render:sim/experiment sim/casting sim/physics sim/spec sim/io sim/geometry sensors nav"
  "sim/rosbag:sim/experiment sim/io nav"
  "sim/video:sim/render sim/experiment sim/casting sim/physics sim/spec sim/io sim/geometry sensors nav"
  "python:sim/experiment sim/casting sim/physics sim/spec sim/io sim/geometry sensors nav"
)
for line in "${allowed[@]}"; do
  folder=${line%%:*}
  pattern="$folder/"
  for dep in ${line#*:}; do pattern="$pattern|$dep/"; done
  report "$folder/ may include only ${line#*:} (and itself)" \
    "$(grep -rnE '#include *"(nav|sensors|sim|python|tools)/' "$folder" --include='*.h' --include='*.cpp' |
      grep -vE "#include *\"($pattern)" | grep -vE "^$folder/[^:]*:[0-9]+:#include \"sim/build_commit.h\"")"
done
report "sim/ has no files outside its folders" "$(find sim -maxdepth 1 -name '*.h' -o -maxdepth 1 -name '*.cpp')"
report "Bullet only in sim/physics/ and sim/casting/ sources (and the bridge sim/physics/bullet_world.h)" \
  "$(grep -rnE '#include *[<"](bt[A-Z]|btBullet|Bullet|BulletCollision|BulletDynamics|LinearMath)' nav sensors sim tools |
    grep -vE '^sim/(physics|casting)/[a-z_]+\.cpp:|^sim/physics/bullet_world\.h:')"
report "the Bullet bridge only inside sim/physics/ and sim/casting/" \
  "$(grep -rn '#include "sim/physics/bullet_world.h"' sim tools | grep -vE '^sim/(physics|casting)/')"
report "yaml-cpp only in sim/spec/ sources and its private yaml_reader.h" \
  "$(grep -rnE '#include *[<"]yaml-cpp' nav sensors sim tools | grep -vE '^sim/spec/([a-z_]+\.cpp|yaml_reader\.h):')"
report "the YAML reader only inside sim/spec/" \
  "$(grep -rn '#include "sim/spec/yaml_reader.h"' nav sensors sim tools | grep -v '^sim/spec/')"
report "Embree only in sim/casting/ sources" \
  "$(grep -rnE '#include *[<"]embree' nav sensors sim tools | grep -vE '^sim/casting/[a-z_]+\.cpp:')"
report "GL and OSMesa only in sim/render/ sources" \
  "$(grep -rnE '#include *[<"]GL/' nav sensors sim tools | grep -vE '^sim/render/[a-z_]+\.cpp:')"
report "ROS headers only in sim/rosbag/ C++17 sources and its private ros_time.h" \
  "$(grep -rnE '#include *[<"](rosbag|ros|sensor_msgs|nav_msgs|geometry_msgs|tf2_msgs|visualization_msgs|std_msgs)/' nav sensors sim tools |
    grep -vE '^sim/rosbag/(bag_[a-z_]+\.cpp|ros_time\.h):')"
report "FFmpeg only in sim/video/ sources" \
  "$(grep -rnE '#include *[<"]lib(avcodec|avformat|avutil|swscale)/' nav sensors sim tools |
    grep -vE '^sim/video/[a-z_]+\.cpp:')"
if [ "$status" -eq 0 ]; then
  echo "every folder includes only what its line allows; Bullet, yaml-cpp, Embree, GL, ROS and FFmpeg stay private"
fi
exit "$status"
