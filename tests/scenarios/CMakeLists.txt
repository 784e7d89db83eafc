# Loader/validator tests (scenario_loader_test) and runner/scenario tests (scenario_run_test).
