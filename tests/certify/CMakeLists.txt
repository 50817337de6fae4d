# test_certify: the IPOPT certificate (certify/) against the paper's best known cost
# and a tightly converged ILQG (so this test links the engine; the library does not).
has_add_test(test_certify test_certificate.cpp test_mode_polish.cpp test_polish_sources.cpp)
target_link_libraries(test_certify PRIVATE has_certify has_ankle)

# The default plan against the certificate on the paper's twelve runs (issue 8's fixed
# subset). Minutes of IPOPT: labelled so that sanitizer runs can leave it out.
add_executable(test_plan_optimality test_plan_optimality.cpp)
target_compile_options(test_plan_optimality PRIVATE ${HAS_WARNINGS})
target_link_libraries(test_plan_optimality PRIVATE has_app GTest::gtest_main)
gtest_discover_tests(test_plan_optimality DISCOVERY_TIMEOUT 60 PROPERTIES LABELS optimality)
