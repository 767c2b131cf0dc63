# CRTP over CAN reassembly: arbitrary frames in, never a packet over 30 payload bytes.
hoop_fuzzer(fuzz_crtp_can crtp_can_fuzz.cpp hoop_can_udp)
