# test_certify: the IPOPT certificate (certify/) against the paper's best known cost
# and a tightly converged ILQG (so this test links the engine; the library does not).
has_add_test(test_certify test_certificate.cpp)
target_link_libraries(test_certify PRIVATE has_certify has_engine)
