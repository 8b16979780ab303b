#!/usr/bin/env bash
# Install what the GPU checks (48-gpu.sh, docs/gpu.md) need: Debian's lavapipe, a
# conformant Vulkan implementation on the CPU (mesa-vulkan-drivers, with the loader
# libvulkan1). Idempotent and quiet when it is there; apt-get update only when missing.
set -euo pipefail
missing=()
for pkg in mesa-vulkan-drivers libvulkan1; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' ||
    missing+=("$pkg")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >/dev/null
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
