# The certificate: direct transcription of the discrete optimal control problem,
# solved by IPOPT from several starts. Independent of engine/: it uses the plant
# (has_model) and nothing of the ILQG search.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(has_certify STATIC
  certificate.cpp
  certificate_starts.cpp
  ipopt_solve.cpp
  mode_polish.cpp
  polish_sources.cpp
  reduced_gradient.cpp
  transcription_nlp.cpp
  transcription_problem.cpp)
target_include_directories(has_certify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(has_certify PUBLIC has_model PRIVATE PkgConfig::IPOPT)
target_compile_options(has_certify PRIVATE ${HAS_WARNINGS})
