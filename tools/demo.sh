#!/usr/bin/env bash
# The main job: the daemon as a vehicle runs it, on the paper's smoke condition. Sets up and
# builds, simulates the `smoke` scenario (two dense plumes on a car-park lap; cached in
# build/demo/smoke after the first run), replays it through lrodomd at full speed while two
# lrodom-echo subscribers read its odometry and its status over DDS (loopback only), and prints
# what a user wants to see: the odometry's mode switches with their times, scans per second, the
# core's time per scan, what the subscriber received, and the APE against the ground truth.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/setup.sh"
# lrodomd publishes on DDS: here on loopback only (config/cyclonedds.xml), with a Discovery Tag of
# this run's own so that nothing else on the host mixes in.
export CYCLONEDDS_URI="file://$root/config/cyclonedds.xml"
export LRODOM_DDS_TAG="lrodom-demo-$$"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root" -B "$root/build/release" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "${launcher[@]}" >/dev/null
cmake --build "$root/build/release" --target lrodom-sim lrodomd lrodom-echo lrodom-eval \
  -j"$(nproc)"

bin="$root/build/release"
sim="$bin/tools/sim/lrodom-sim"
daemon="$bin/daemon/app/lrodomd"
echo_tool="$bin/tools/echo/lrodom-echo"
grade="$bin/tools/eval/lrodom-eval"
demo="$root/build/demo"
run="$demo/smoke"
mkdir -p "$demo"

echo
echo "== lrodom: the smoke scenario through lrodomd, read back over DDS =="
# The run is the simulator's output for this scenario: keep it while the simulator and the
# scenario are the same ones.
key=$(cat "$sim" "$root/config/scenarios/smoke.yaml" "$root/config/scenarios/carpark.yaml" |
      sha256sum | cut -d' ' -f1)
if [[ -f "$run/cache-key" && "$(cat "$run/cache-key")" == "$key" ]]; then
  echo "simulated run: $run (cached)"
else
  echo "\$ lrodom-sim --scenario smoke --out $run   (once; a few minutes)"
  rm -rf "$run"
  "$sim" --scenario smoke --out "$run" --quiet
  echo "$key" >"$run/cache-key"
fi

# The subscribers first; the replay starts once both have matched, so they miss nothing.
"$echo_tool" --timeout 5 --tum "$demo/received.tum" >"$demo/odometry.yaml" 2>"$demo/echo.log" &
odometry_pid=$!
"$echo_tool" --topic status --timeout 5 >"$demo/status.yaml" 2>"$demo/status.log" &
status_pid=$!
echo "\$ lrodomd --config $run/lrodomd.yaml --replay-pcap $run/lidar.pcap \\"
echo "          --replay-candump $run/can.log --wait-for-readers 2 --tum-out $demo/lrodomd.tum"
echo "  (lrodom-echo reads rt/lrodom/odometry and rt/lrodom/status meanwhile)"
"$daemon" --config "$run/lrodomd.yaml" --replay-pcap "$run/lidar.pcap" \
  --replay-candump "$run/can.log" --wait-for-readers 2 --tum-out "$demo/lrodomd.tum" \
  >"$demo/lrodomd.log" 2>&1 || { cat "$demo/lrodomd.log"; exit 1; }
wait "$odometry_pid" || { cat "$demo/echo.log"; exit 1; }
wait "$status_pid" || { cat "$demo/status.log"; exit 1; }

log="$demo/lrodomd.log"
start=$(awk '!/^#/ {print $1; exit}' "$run/groundtruth.tum")
echo
echo "mode switches (seconds into the run, scan):"
grep -o 'odometry mode: .*' "$log" |
  sed -E 's/odometry mode: (.*) at scan ([0-9]+) \(([0-9.]+) s\)/\3 \2 \1/' |
  awk -v t0="$start" '{printf "  %7.1f s  scan %5d  %s %s %s\n", $1 - t0, $2, $3, $4, $5}'
grep -o '[0-9]* scans (.*real time)' "$log" |
  sed -E 's/^([0-9]+) scans .* ([0-9.]+) s of data in ([0-9.]+) s \(([0-9.]+)x real time\)/\1 \2 \3 \4/' |
  awk '{printf "scans: %d (%.1f s of data) in %.1f s: %.0f scans/s, %.1fx real time\n",
        $1, $2, $3, $1 / $3, $4}'
grep -o 'core time per scan: .*' "$log"
sent=$(wc -l <"$demo/lrodomd.tum")
got=$(wc -l <"$demo/received.tum")
if cmp -s "$demo/lrodomd.tum" "$demo/received.tum"; then
  echo "subscriber: $got of $sent odometry samples received, in order, equal to --tum-out"
else
  echo "subscriber: $got of $sent odometry samples received, NOT equal to --tum-out"
  exit 1
fi
last_status=$(awk '/^header:/{block=""} {block=block $0 "\n"} END{printf "%s", block}' \
              "$demo/status.yaml")
echo "last status: $(echo "$last_status" | grep -E '^(mode_name|scans|overruns):' | tr '\n' ' ')"
echo
echo "\$ lrodom-eval --interpolate $run/groundtruth.tum $demo/received.tum   (SE(3) alignment)"
"$grade" --interpolate "$run/groundtruth.tum" "$demo/received.tum" |
  grep -E '^(APE|drift)'
echo
echo "logs: $log; samples as ros2 topic echo prints them: $demo/odometry.yaml, $demo/status.yaml"
