# test_analysis: spectra, crossover, band shares and tracking error against answers
# known in closed form (docs/spectra.md).
has_add_test(test_analysis
  test_band_power.cpp
  test_crossover.cpp
  test_spectrum.cpp
  test_tracking_error.cpp)
target_link_libraries(test_analysis PRIVATE has_analysis)
