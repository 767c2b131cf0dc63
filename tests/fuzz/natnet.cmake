# NatNet decoders (io/wire/natnet_*): the first input byte picks the bitstream version.
hoop_fuzzer(fuzz_natnet_frame natnet_frame_fuzz.cpp hoop_natnet)
hoop_fuzzer(fuzz_natnet_modeldef natnet_modeldef_fuzz.cpp hoop_natnet)
