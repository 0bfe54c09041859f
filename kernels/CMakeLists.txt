# The hot code. Only the per-arch kernel files get instruction-set flags; everything else,
# including the dispatch table and the scalar reference, is baseline x86-64.
add_library(ewhflex_kernels STATIC
  kernel_reference.cpp
  kernel_avx2.cpp
  kernel_avx512bw.cpp
  kernel_table.cpp)
target_include_directories(ewhflex_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ewhflex_kernels PUBLIC ewhflex_flags xsimd Random123)

set_source_files_properties(kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64-v3")
# GCC 12 false -Wmaybe-uninitialized inside its own AVX-512 headers (G5, GCC PR 105593);
# at -O0 GCC 12's avx512bw blend macros reject xsimd batches, so that TU is always optimised (G4).
set_source_files_properties(kernel_avx512bw.cpp PROPERTIES COMPILE_OPTIONS
  "-march=x86-64-v4;-Wno-uninitialized;-Wno-maybe-uninitialized;$<$<CONFIG:Debug>:-O2>")
