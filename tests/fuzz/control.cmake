# The control protocol (daemon/control: the framer and the request and reply parsers) and
# the YAML loaders (config/), the inputs that come from other processes and from operators.
hoop_fuzzer(fuzz_control_request control_request_fuzz.cpp hoop_control)
hoop_fuzzer(fuzz_config_loader config_loader_fuzz.cpp hoop_config)
hoop_fuzzer(fuzz_scenario_loader scenario_loader_fuzz.cpp hoop_config)
