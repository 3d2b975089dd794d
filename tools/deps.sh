#!/usr/bin/env bash
# deps.sh - installs what qcsg needs to build and test, from Debian's packages.
# Idempotent and quiet: when everything is there it prints nothing and installs nothing.
set -eu
pkgs=(make gcc clang libc6-dev libpng-dev libcriterion-dev openscad povray xvfb xauth time)
missing=()
for p in "${pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq >/dev/null
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
