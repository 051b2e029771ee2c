#!/usr/bin/env bash
# The main job for now: decode the bundled real Velodyne capture (as its product id says, then
# as the VLP-16 its cadence shows, writing every point to a CSV); then simulate 30 s of the
# car-park scenario with lrodom-sim, read its LiDAR capture and CAN log back with the same
# decoders, replay them through the whole odometry pipeline (drivers, radar, selector, filter)
# and grade its trajectory against the simulator's ground truth with lrodom-eval.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/setup.sh"
# lrodomd publishes on DDS: here on loopback only (config/cyclonedds.xml).
export CYCLONEDDS_URI="file://$root/config/cyclonedds.xml"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root" -B "$root/build/release" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "${launcher[@]}" >/dev/null
cmake --build "$root/build/release" --target lrodom-inspect lrodom-sim lrodom-bench lrodom-eval \
  lrodomd -j"$(nproc)"

inspect="$root/build/release/tools/inspect/lrodom-inspect"
sim="$root/build/release/tools/sim/lrodom-sim"
bench="$root/build/release/tools/bench/lrodom-bench"
grade="$root/build/release/tools/eval/lrodom-eval"
daemon="$root/build/release/daemon/app/lrodomd"
capture="$root/test/data/hdl32e_real_capture.pcap"
run() { echo; echo "\$ $*"; "$@"; }

echo
echo "\$ lrodom-inspect pcap test/data/hdl32e_real_capture.pcap"
"$inspect" pcap "$capture"
echo
echo "\$ lrodom-inspect pcap test/data/hdl32e_real_capture.pcap --model vlp16 --csv build/demo-points.csv"
"$inspect" pcap "$capture" --model vlp16 --csv "$root/build/demo-points.csv"

out="$root/build/demo-sim"
run "$sim" --scenario carpark --duration 30 --out "$out"
run "$inspect" pcap "$out/lidar.pcap"
run "$inspect" candump "$out/can.log"
run "$bench" lio --config "$out/lrodomd.yaml" --pcap "$out/lidar.pcap" --candump "$out/can.log" \
  --groundtruth "$out/groundtruth.tum" --tum-out "$out/odometry.tum"
run "$grade" --interpolate --align posyaw "$out/groundtruth.tum" "$out/odometry.tum"
# The same captures through the daemon's own threads and rings: the same poses, byte for byte.
run "$daemon" --config "$out/lrodomd.yaml" --replay-pcap "$out/lidar.pcap" \
  --replay-candump "$out/can.log" --tum-out "$out/lrodomd.tum"
run cmp "$out/odometry.tum" "$out/lrodomd.tum"
echo "lrodomd's poses are lrodom-bench's, byte for byte"
