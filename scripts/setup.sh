#!/usr/bin/env bash
# Installs every build and test dependency of tcap from Debian 12 packages.
# Idempotent: packages already present are left alone. Must run as root (or with sudo).
#   bash scripts/setup.sh            what building and running tcap need
#   bash scripts/setup.sh --tests    also what only the tests need (scripts/test.sh), containers included
#   bash scripts/setup.sh --containers   also Podman, for scripts/containers.sh
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git procps iproute2
  libeigen3-dev libceres-dev libopencv-dev libopencv-contrib-dev libdlib-dev libdlib-data
  nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libprotobuf-dev protobuf-compiler libonnx-dev
  cyclonedds-dev cyclonedds-tools libssl-dev
  libopenexr-dev prometheus-cpp-dev
  zlib1g-dev libpugixml-dev libtomlplusplus-dev liblo-dev libcivetweb-dev
  libtinygltf-dev libassimp-dev
)
# Test-only: real clients for the exports and the viewer (tests/fusion/export/
# blender_import_test.cc imports tcap's BVH, GLB and FBX files in Blender, whose glTF
# importer needs numpy; tests/orchestration/cli/view_command_test.cc opens `tcap view` in
# headless Chromium); scripts/fuzz.sh builds the libFuzzer harnesses with clang-14 and its
# sanitizer runtimes.
test_packages=(blender python3-numpy chromium clang-14 libclang-rt-14-dev)
# Container images and rigs (scripts/containers.sh): Podman with runc (crun refuses hybrid
# cgroups), compose files, debootstrap for the debian:12 base image without a registry, and
# two of Podman's recommends that --no-install-recommends leaves out: the CNI dnsname plugin
# (without it a network resolves no service names, and the compose rig's DDS peers "fusion",
# "edge-0", ... are unknown addresses: 0 frames) and catatonit, the pause binary every
# `podman kube play` pod needs.
container_packages=(podman podman-compose runc debootstrap golang-github-containernetworking-plugin-dnsname catatonit)
case "${1:-}" in
  --tests) packages+=("${test_packages[@]}" "${container_packages[@]}") ;;
  --containers) packages+=("${container_packages[@]}") ;;
esac

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
