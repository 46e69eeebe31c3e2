#!/usr/bin/env bash
# Installs the Debian packages parkrl needs (only those missing) and exports
# SUMO_HOME. Idempotent; safe to source (`. tools/setup.sh`) or to run.
set -euo pipefail

PARKRL_PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git python3
  sumo sumo-tools
  libpugixml-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libeigen3-dev libopencv-dev libode-dev libpcl-dev libboost-dev
  libopenmpi-dev openmpi-bin
  libompl-dev
  pybind11-dev python3-dev python3-numpy libonnx-dev libprotobuf-dev python3-onnx python3-torch libopenblas0-pthread
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev
)

missing=()
for pkg in "${PARKRL_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if ((${#missing[@]} > 0)); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
  "${sudo_cmd[@]}" apt-get clean
fi

# SUMO_HOME is only set in login shells (docs/toolchain.md); without it SUMO cannot
# resolve its XML schemas offline.
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
