# Headless Chromium (Debian's package; WebGL2 through SwiftShader) for the three.js plugin's
# tests (tests/test_viewer_three.py, marked browser), and the plugin's npm packages
# (viewers/three/package-lock.json: three.js, esbuild, mikktspace) to rebuild and check its bundle.
set -euo pipefail
cd "$(dirname "$0")/../.."
need=()
command -v chromium >/dev/null 2>&1 || need+=(chromium)
command -v node >/dev/null 2>&1 || need+=(nodejs)
command -v npm >/dev/null 2>&1 || need+=(npm)
if [ "${#need[@]}" -gt 0 ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
fi
(cd viewers/three && npm ci --no-audit --no-fund --loglevel=error)
command -v chromium >/dev/null
node -e 'require.resolve("./viewers/three/node_modules/three/package.json")'
