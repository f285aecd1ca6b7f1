# test_report: rendu report's error figures, ground truth, Pareto front and heat map colours (the command itself is
# tests/scripts/report.sh).
add_executable(test_report test_report.cpp)
target_link_libraries(test_report PRIVATE app_report GTest::gtest_main rendu_warnings)
gtest_discover_tests(test_report DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
