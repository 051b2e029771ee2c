#!/usr/bin/env bash
# check_unit.sh UNIT_FILE: checks lrodomd's configured systemd unit (the one CMake generates from
# systemd/lrodomd.service.in) without installing it and without a running systemd.
#
#   1. systemd-analyze verify prints nothing: no unknown or invalid directive, no dependency that
#      does not resolve, no ExecStart= that is not an absolute path to an executable.
#   2. systemd-analyze security --offline=yes --threshold=20 passes: overall exposure <= 2.0.
#   3. what the daemon relies on is there: Type=notify, a non-zero WatchdogSec=, LimitRTPRIO= and
#      LimitMEMLOCK= above zero; no unit-wide CPUSchedulingPolicy=, no RestrictRealtime=yes (it
#      would refuse the per-thread SCHED_FIFO those rlimits are for), no root user.
#
# usage: check_unit.sh UNIT_FILE
# exit:  0 pass, 1 fail, 2 usage, 77 skip (no systemd-analyze, or one older than 250, the first
#        with --offline=; no stock units to resolve the dependencies against)
#
# The ExecStart= binary. verify insists that the binary ExecStart= names exists and is executable,
# and the configured unit names the *installed* path (/usr/local/bin/lrodomd, say), which a build
# tree does not have. Rewriting ExecStart= to some binary that exists would check a different unit,
# so instead both commands run with --root= on a scratch directory: the unit goes into its
# /etc/systemd/system unchanged, the host's stock units (sysinit.target, network-online.target,
# ...) are copied into its /usr/lib/systemd/system so that the dependencies resolve, and an
# executable stub stands at every absolute Exec*= path (systemd's own test of verify --root= does
# the same). The --root= also keeps this host's /etc/systemd (drop-ins for an installed lrodomd, a
# masked target) from changing the verdict.
# What this does check: the unit exactly as configured, byte for byte, including that its Exec*=
# paths are absolute and that its dependencies exist on a stock system like this one.
# What it does not: that lrodomd is installed at that path, that the configuration files exist,
# or that the daemon actually runs under this sandbox (seccomp filter, namespaces, rlimits) --
# that takes a real systemd as PID 1 (systemctl start on a target machine).

set -euo pipefail

readonly max_exposure=2.0   # --threshold is in tenths: 20

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

skip() {
  echo "SKIP: $*" >&2
  exit 77
}

[[ $# -eq 1 ]] || { echo "usage: $0 UNIT_FILE (the configured lrodomd.service)" >&2; exit 2; }
unit_file=$1
[[ -f $unit_file && -r $unit_file ]] || fail "$unit_file: no such readable file"
unit_name=$(basename -- "$unit_file")
[[ $unit_name == *.service ]] ||
  fail "$unit_file: the name must end in .service (systemd takes the unit's name from it)"

command -v systemd-analyze >/dev/null 2>&1 || skip "systemd-analyze is not installed"
version=$(systemd-analyze --version | awk 'NR == 1 { print $2 }')
[[ $version =~ ^[0-9]+$ ]] ||
  skip "cannot tell systemd-analyze's version from: $(systemd-analyze --version | head -n 1)"
((version >= 250)) || skip "systemd-analyze $version is older than 250: no security --offline="

# The environment must not steer systemd-analyze: a unit path of the caller's, debug logging (its
# lines would count as verify's output), colours.
unset SYSTEMD_UNIT_PATH SYSTEMD_LOG_LEVEL SYSTEMD_LOG_TARGET SYSTEMD_LOG_LOCATION SYSTEMD_LOG_TIME
export SYSTEMD_COLORS=0 SYSTEMD_PAGER=

# A template passed by mistake, or a variable CMake did not know, leaves @NAME@ behind.
if grep -nE '@[A-Za-z_][A-Za-z0-9_]*@' "$unit_file" | grep -vE '^[0-9]+:[[:space:]]*[#;]' >&2; then
  fail "$unit_file: @VARIABLE@ left unsubstituted (is this the configured unit, not the .in?)"
fi

# Effective settings, "Section.Key=value" per line, as systemd reads them: comments dropped,
# backslash-continued lines joined, "Key = value" trimmed, and an empty assignment clearing the
# key's earlier ones. Only the last line of a key matters below (systemd: the last one wins for
# single-valued keys).
settings=$(awk '
  function trim(s) { sub(/^[[:space:]]+/, "", s); sub(/[[:space:]]+$/, "", s); return s }
  {
    line = $0
    if (cont != "") {
      if (line ~ /^[[:space:]]*[#;]/) next       # a comment inside a continuation is skipped
      line = cont " " trim(line)
      cont = ""
    }
    if (line ~ /\\$/) { cont = substr(line, 1, length(line) - 1); next }
    line = trim(line)
    if (line == "" || line ~ /^[#;]/) next
    if (line ~ /^\[.*\]$/) { section = substr(line, 2, length(line) - 2); next }
    eq = index(line, "=")
    if (eq == 0) next
    print section "." trim(substr(line, 1, eq - 1)) "=" trim(substr(line, eq + 1))
  }' "$unit_file")

# The last value of Section.Key; empty when unset or cleared.
value_of() {
  printf '%s\n' "$settings" | awk -v key="$1" '
    index($0, key "=") == 1 { v = substr($0, length(key) + 2) }
    END { print v }'
}

is_true() {
  case ${1,,} in
    1 | yes | y | true | t | on) return 0 ;;
    *) return 1 ;;
  esac
}

# --- the daemon's own requirements -------------------------------------------------------------

problems=()

type=$(value_of Service.Type)
[[ $type == notify ]] ||
  problems+=("Type=${type:-(unset: simple)}, not notify: READY=1 would be ignored")

notify_access=$(value_of Service.NotifyAccess)
[[ -n $notify_access && $notify_access != none ]] ||
  problems+=("NotifyAccess=${notify_access:-(unset)}: the daemon's notifications would be refused")

watchdog=$(value_of Service.WatchdogSec)
if [[ -z $watchdog ]]; then
  problems+=("no WatchdogSec=: a hung daemon would never be restarted")
elif [[ ${watchdog,,} =~ ^0+(\.0*)?[[:space:]]*(us|usec|ms|msec|s|sec|m|min)?$ ||
  ${watchdog,,} == infinity ]]; then
  problems+=("WatchdogSec=$watchdog turns the watchdog off")
fi

if printf '%s\n' "$settings" | grep -q '^Service\.CPUSchedulingPolicy='; then
  problems+=("CPUSchedulingPolicy= is set: every thread would get it (priorities are per thread)")
fi

rtprio=$(value_of Service.LimitRTPRIO)
if [[ -z $rtprio ]]; then
  problems+=("no LimitRTPRIO=: SCHED_FIFO would be refused to the unprivileged daemon")
elif [[ ! ${rtprio,,} =~ ^(infinity|[0-9]+)(:(infinity|[0-9]+))?$ ]]; then
  problems+=("LimitRTPRIO=$rtprio is not a priority (1..99, or SOFT:HARD)")
elif [[ ${rtprio%%:*} =~ ^0+$ ]]; then
  problems+=("LimitRTPRIO=$rtprio: 0 refuses SCHED_FIFO")
fi

memlock=$(value_of Service.LimitMEMLOCK)
if [[ -z $memlock ]]; then
  problems+=("no LimitMEMLOCK=: mlockall would be refused beyond the default limit (a few MiB)")
elif [[ ${memlock%%:*} =~ ^0+[[:alpha:]]*$ ]]; then
  problems+=("LimitMEMLOCK=$memlock: 0 refuses mlockall")
fi

restrict_realtime=$(value_of Service.RestrictRealtime)
if [[ -n $restrict_realtime ]] && is_true "$restrict_realtime"; then
  problems+=("RestrictRealtime=$restrict_realtime refuses SCHED_FIFO whatever LimitRTPRIO= says")
fi

user=$(value_of Service.User)
dynamic_user=$(value_of Service.DynamicUser)
if [[ $user == root || $user == 0 ]]; then
  problems+=("User=$user: the daemon must not run as root")
elif [[ -z $user ]] && ! { [[ -n $dynamic_user ]] && is_true "$dynamic_user"; }; then
  problems+=("neither User= nor DynamicUser=yes: the daemon would run as root")
fi

# --- a scratch root for systemd-analyze (see the top: why, and what it does not check) -----------

stock_units=
for dir in /usr/lib/systemd/system /lib/systemd/system; do
  if [[ -f $dir/sysinit.target ]]; then
    stock_units=$dir
    break
  fi
done
[[ -n $stock_units ]] ||
  skip "no stock systemd units here (no sysinit.target): verify cannot resolve dependencies"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/check_unit.XXXXXX")
trap 'rm -rf -- "$scratch"' EXIT
root=$scratch/root
mkdir -p "$root/usr/lib/systemd" "$root/etc/systemd/system"
cp -a -- "$stock_units" "$root/usr/lib/systemd/system"
cp -- "$unit_file" "$root/etc/systemd/system/$unit_name"

# A stub at every absolute Exec*= path; the prefixes systemd allows before it (-@:+!) go first.
while IFS= read -r command_line; do
  executable=${command_line%%[[:space:]]*}
  executable=$(sed -E 's/^[-@:+!]+//' <<<"$executable")
  [[ $executable == /* ]] || continue   # verify itself reports a relative path
  [[ -e $root$executable ]] && continue
  mkdir -p -- "$(dirname -- "$root$executable")"
  printf '#!/bin/sh\nexit 0\n' >"$root$executable"
  chmod 755 -- "$root$executable"
done < <(printf '%s\n' "$settings" | sed -nE 's/^Service\.Exec[A-Za-z]+=(.+)$/\1/p')

# --- systemd-analyze verify: nothing at all on stdout or stderr ----------------------------------

verify_status=0
verify_output=$(systemd-analyze --no-pager verify --root="$root" "$unit_name" 2>&1) ||
  verify_status=$?
if [[ -n $verify_output || $verify_status -ne 0 ]]; then
  problems+=("systemd-analyze verify (exit $verify_status) printed:
$verify_output")
else
  echo "verify: no output"
fi

# --- systemd-analyze security: overall exposure <= 2.0 -------------------------------------------

security_status=0
security_output=$(systemd-analyze --no-pager security --offline=yes --threshold=20 \
  --root="$root" "$unit_name" 2>&1) || security_status=$?
exposure_line=$(grep -m 1 'Overall exposure level' <<<"$security_output" || true)
exposure=$(sed -nE 's/.*Overall exposure level for [^:]*: ([0-9]+(\.[0-9]+)?).*/\1/p' \
  <<<"$exposure_line")
if [[ -z $exposure ]]; then
  problems+=("systemd-analyze security (exit $security_status) printed no overall exposure:
$security_output")
else
  echo "security: ${exposure_line}"
  if [[ $security_status -ne 0 ]] ||
    ! awk -v e="$exposure" -v max="$max_exposure" 'BEGIN { exit !(e + 0 <= max + 0) }'; then
    # The whole table: each line that is not a check mark says what the exposure comes from.
    problems+=("exposure $exposure is above $max_exposure (security exit $security_status):
$security_output")
  fi
fi

if ((${#problems[@]} > 0)); then
  for p in "${problems[@]}"; do echo "FAIL: $unit_file: $p" >&2; done
  exit 1
fi
echo "PASS: $unit_file"
