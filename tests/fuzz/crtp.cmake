# The CRTP decoders and the emulator's uplink parsing (seeds: corpus/fuzz_crtp_downlink/,
# real packets as the firmware and cflib send them).
hoop_fuzzer(fuzz_crtp_downlink crtp_downlink_fuzz.cpp hoop_crtp)
