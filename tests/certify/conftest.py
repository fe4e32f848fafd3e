def pytest_configure(config):
    config.addinivalue_line("markers", "integration: uses the planner's API (the certifier core never does)")
