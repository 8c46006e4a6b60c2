# python/: the external-policy client (mend_policy.py) and its examples (retry.py, best_fit.py),
# with the standard library's unittest. The checks against the schemas of
# tools/campaign/external/schema/ need python3-jsonschema; without it they are skipped, saying so.
add_test(NAME python_client
         COMMAND python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/python/tests
                 -t ${PROJECT_SOURCE_DIR}/python/tests)
# no __pycache__ left in the source tree
set_tests_properties(python_client PROPERTIES TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
