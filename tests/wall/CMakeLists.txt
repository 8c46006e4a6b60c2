# The include wall between belief (core/, recovery/) and truth (sim/, render/, tools/).
add_test(NAME include_wall COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/include_wall.sh
                                   ${PROJECT_SOURCE_DIR})
add_test(NAME include_wall_self_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/include_wall.sh --self-test)
set_tests_properties(include_wall include_wall_self_test PROPERTIES LABELS wall)

# Every repository path that a comment or a README names exists.
add_test(NAME path_check COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/path_check.sh
                                 ${PROJECT_SOURCE_DIR})
add_test(NAME path_check_self_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/path_check.sh --self-test)
set_tests_properties(path_check path_check_self_test PROPERTIES LABELS wall)
