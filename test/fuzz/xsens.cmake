# Fuzz target for the Xsens MTi sample assembler and its clock mapper (drivers/xsens);
# test/fuzz/CMakeLists.txt includes this file after defining lrodom_add_fuzzer. Seeds:
# corpus/fuzz_imu_assembler/, streams of well-formed groups written from the MTi's CAN format.
lrodom_add_fuzzer(fuzz_imu_assembler fuzz_imu_assembler.cpp lrodom_drivers_xsens)
