# Output formats shared by the three processes: snapshot series (HDF5 + XDMF),
# the coupler's history table (HDF5 + CSV) and the JSON run summary. Every file
# is written beside its final name and renamed into place, so a killed process
# never leaves a half-written file under a final name.
add_library(protocol_output STATIC
  atomic_file.cpp
  h5_file.cpp
  xdmf_writer.cpp
  snapshot_series.cpp
  history_table.cpp
  run_summary.cpp
  checkpoint_archive.cpp)
target_include_directories(protocol_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(protocol_output PUBLIC HDF5::HDF5)
target_compile_features(protocol_output PUBLIC cxx_std_20)
