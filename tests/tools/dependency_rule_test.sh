#!/usr/bin/env bash
# The dependency rule of DESIGN.md: nav/ and sensors/ include no simulator, YAML or GL header;
# sim/ outside sim/render/ includes neither sim/render/ nor GL; sim/render/ public headers keep
# OSMesa and GL types out.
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
report "nav/ and sensors/ must not include Bullet, yaml-cpp, GL or sim/" \
  "$(grep -rnE '#include *[<"](bt[A-Z]|btBullet|Bullet|BulletCollision|BulletDynamics|LinearMath|yaml-cpp|GL/|sim/)' nav sensors)"
report "sim/ outside sim/render/ must not include sim/render/, GL or OSMesa" \
  "$(grep -rnE '#include *[<"](sim/render/|GL/)' sim --include='*.h' --include='*.cpp' | grep -v '^sim/render/')"
if [ -d sim/render ]; then
  report "sim/render/ public headers must not include GL or OSMesa" \
    "$(grep -nE '#include *[<"]GL/' sim/render/*.h)"
fi
if [ "$status" -eq 0 ]; then
  echo "nav/ and sensors/ are free of Bullet, yaml-cpp, GL and sim/ headers; GL stays inside sim/render/*.cpp"
fi
exit "$status"
