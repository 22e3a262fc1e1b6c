# Window sizing and bookkeeping of the coupling loop; no sockets.
add_library(coupler_coupling STATIC window_policy.cpp energy_balance.cpp)
target_include_directories(coupler_coupling PUBLIC ${PROJECT_SOURCE_DIR})
