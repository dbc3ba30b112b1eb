# Headless OpenGL (Mesa llvmpipe through EGL) for the preview renderer, NVIDIA Texture Tools as a
# speed baseline, glslangValidator to check shaders offline.
set -euo pipefail
need=()
for pkg in libegl1 libegl-mesa0 libgl1-mesa-dri libnvtt-bin glslang-tools; do
  dpkg -s "$pkg" >/dev/null 2>&1 || need+=("$pkg")
done
if [ "${#need[@]}" -gt 0 ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
fi
