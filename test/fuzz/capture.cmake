# Fuzz targets for the capture readers (drivers/capture); test/fuzz/CMakeLists.txt includes this
# file after defining lrodom_add_fuzzer. Seeds: corpus/<target>/, written from the formats'
# specifications, plus the first 5 records of test/data/hdl32e_real_capture.pcap.
lrodom_add_fuzzer(fuzz_frame_decoder fuzz_frame_decoder.cpp lrodom_drivers_capture)
lrodom_add_fuzzer(fuzz_pcap_reader fuzz_pcap_reader.cpp lrodom_drivers_capture)
