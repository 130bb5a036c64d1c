#!/usr/bin/env bash
# Installs the Debian 12 packages hexable needs. Idempotent: quiet when all are present.
set -euo pipefail
PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev libgtest-dev librapidcheck-dev libcgal-dev libgmp-dev libmpfr-dev
  libnauty2-dev libomp-14-dev libcli11-dev nlohmann-json3-dev libbenchmark-dev liblbfgspp-dev
  snakemake python3-matplotlib
)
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
