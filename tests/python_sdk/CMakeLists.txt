# The Python agent SDK's own tests (agent/python/tests) with pytest of build/pyenv (tools/fleet
# setup installs it). pytest exits 5 when it collects no tests: that fails this test, as it must
# (a registration that finds nothing is broken, not green).
add_test(NAME python_sdk_test
         COMMAND ${PROJECT_BINARY_DIR}/pyenv/bin/python -m pytest -q -p no:cacheprovider
                 ${PROJECT_SOURCE_DIR}/agent/python/tests)
set_tests_properties(python_sdk_test PROPERTIES
  TIMEOUT 120
  LABELS python
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${PROJECT_BINARY_DIR}/lcmtypes/python")
