# Fuzz target for the candump log reader (drivers/capture/candump_*); test/fuzz/CMakeLists.txt
# includes this file after defining lrodom_add_fuzzer. Seeds: corpus/fuzz_candump/, one file per
# construct of the candump -l grammar, written by hand.
lrodom_add_fuzzer(fuzz_candump fuzz_candump.cpp lrodom_drivers_capture)
