#!/usr/bin/env bash
# check_install.sh BUILD_DIR: `cmake --install` into a scratch prefix puts the daemon, the echo
# tool, the systemd unit, the configuration and the Cyclone DDS XML where a Debian system looks
# for them (bin/, lib/systemd/system/, etc/lrodom/), and the installed configuration loads.
# exit: 0 pass, 1 fail, 2 usage
set -euo pipefail

[[ $# -eq 1 ]] || { echo "usage: $0 BUILD_DIR" >&2; exit 2; }
build=$1
fail() { echo "FAIL: $*" >&2; exit 1; }

prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >"$prefix.log" 2>&1 ||
  fail "cmake --install: $(cat "$prefix.log")"
rm -f "$prefix.log"
for f in bin/lrodomd bin/lrodom-echo lib/systemd/system/lrodomd.service \
         etc/lrodom/lrodomd.yaml etc/lrodom/cyclonedds.xml; do
  [[ -f "$prefix/$f" ]] || fail "$f was not installed"
done
[[ -x "$prefix/bin/lrodomd" ]] || fail "bin/lrodomd is not executable"
"$prefix/bin/lrodomd" --check-config "$prefix/etc/lrodom/lrodomd.yaml" >/dev/null ||
  fail "the installed configuration does not load"
# The unit names the configured install paths, the config and the XML beside each other.
grep -q '^ExecStart=/.*/lrodomd --config /.*/lrodom/lrodomd.yaml$' \
  "$prefix/lib/systemd/system/lrodomd.service" || fail "the unit's ExecStart= is not configured"
grep -q '^Environment=CYCLONEDDS_URI=file:///.*/lrodom/cyclonedds.xml$' \
  "$prefix/lib/systemd/system/lrodomd.service" || fail "the unit's CYCLONEDDS_URI is not configured"
echo "PASS: installed and loads"
