# has_analysis: what a plan's time series say about the torque split (power spectra,
# the crossover frequency, band shares, the tracking error). Plain series in, no engine
# or plant types, so it works on any plan. FFT: Eigen's FFT module (docs/spectra.md).
add_library(has_analysis STATIC
  band_power.cpp
  crossover.cpp
  series_check.cpp
  spectrum.cpp
  tracking_error.cpp)
target_include_directories(has_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(has_analysis PUBLIC Eigen3::Eigen)
target_compile_options(has_analysis PRIVATE ${HAS_WARNINGS})
