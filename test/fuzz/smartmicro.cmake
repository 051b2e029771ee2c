# Fuzz target for the smartmicro radar cycle assembler (drivers/smartmicro);
# test/fuzz/CMakeLists.txt includes this file after defining lrodom_add_fuzzer. Seeds:
# corpus/fuzz_radar_assembler/, whole cycles built around the golden frames of the decoder tests.
lrodom_add_fuzzer(fuzz_radar_assembler fuzz_radar_assembler.cpp lrodom_drivers_smartmicro)
