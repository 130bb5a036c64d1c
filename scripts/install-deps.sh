#!/usr/bin/env bash
# Installs the Debian 12 packages hexable needs. Idempotent: quiet when all are present.
# --hexme adds what the workflow needs to mesh a HexMe checkout (`--config hexme=DIR`): Debian's
# gmsh 4.8.4 with its Python module, and PyYAML for the models' meta/*.yaml. --fuzz adds what
# scripts/fuzz.sh needs: clang 14 and its compiler-rt (the libFuzzer, ASan and UBSan runtimes).
set -euo pipefail
PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev libgtest-dev librapidcheck-dev libcgal-dev libgmp-dev libmpfr-dev
  libnauty2-dev libomp-14-dev libcli11-dev nlohmann-json3-dev libbenchmark-dev liblbfgspp-dev libsuitesparse-dev libopenblas0-serial
  snakemake python3-matplotlib
)
for arg in "$@"; do
  case "$arg" in
    --hexme) PACKAGES+=(python3-gmsh python3-yaml) ;;
    --fuzz) PACKAGES+=(clang-14 libclang-rt-14-dev) ;;
    *) echo "install-deps: unknown option $arg (--hexme, --fuzz)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
