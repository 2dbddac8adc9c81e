#!/usr/bin/env bash
# Installs the Debian 12 packages erosim builds and runs with, if any are missing.
# As root it runs apt-get itself; otherwise it prints the exact command and stops.
set -euo pipefail
packages=(
  g++ cmake make pkg-config
  libtomlplusplus-dev libcli11-dev libfmt-dev libmuparser-dev libeigen3-dev libgtest-dev
  gnuplot-nox python3-vtk9
  libopenmpi-dev openmpi-bin
  chromium-headless-shell
)
# chromium-headless-shell: the browser the report test opens report.html in (tests/cases/
# test_report_browser.cpp); erosim itself never needs it.
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "erosim: installing missing packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "erosim: not root. Run:  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
