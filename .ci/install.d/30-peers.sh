# Real consumers of baked assets: OpenSceneGraph (osgconv reads .osgt back, tests/test_bake_peers.py)
# and the Khronos glTF validator (npm gltf-validator, pinned in tests/peers/package-lock.json).
set -euo pipefail
cd "$(dirname "$0")/../.."
need=()
command -v osgconv >/dev/null 2>&1 || need+=(openscenegraph)
# one offscreen frame through OSG (osgautocapture) needs an X server: Xvfb
command -v xvfb-run >/dev/null 2>&1 || need+=(xvfb xauth libgl1-mesa-dri)
command -v node >/dev/null 2>&1 || need+=(nodejs)
command -v npm >/dev/null 2>&1 || need+=(npm)
if [ "${#need[@]}" -gt 0 ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
fi
(cd tests/peers && npm ci --no-audit --no-fund --loglevel=error)
command -v osgconv >/dev/null
node -e 'require("./tests/peers/node_modules/gltf-validator")'
# MikkTSpace itself (npm mikktspace, WebAssembly build) for the tangent agreement tests.
(cd tests/peers/mikktspace && npm ci --no-audit --no-fund --loglevel=error)
node -e 'require("./tests/peers/mikktspace/node_modules/mikktspace")'
