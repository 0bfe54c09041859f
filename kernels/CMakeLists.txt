# The hot code. Only the per-instruction-set kernel files get instruction-set flags;
# everything else, including the dispatch table and the scalar reference, is the target's
# baseline, so the reference builds and runs on any 64-bit Linux.
add_library(ewhflex_kernels STATIC kernel_reference.cpp kernel_table.cpp)
target_include_directories(ewhflex_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ewhflex_kernels PUBLIC ewhflex_flags xsimd Random123 PRIVATE fmt::fmt)

if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  # Each list is both its kernel's flags (-m<name> each) and what its CPU check verifies
  # (cpu_x86.cpp reads the list from EWHFLEX_<KERNEL>_ISA): -mavx2 alone would also switch on
  # the SSE and POPCNT extensions named here, so they are spelled out and checked.
  set(avx2_isa sse3 ssse3 sse4.1 sse4.2 popcnt xsave avx avx2)
  set(avx512bw_isa ${avx2_isa} avx512f avx512cd avx512dq avx512bw avx512vl)
  target_sources(ewhflex_kernels PRIVATE kernel_avx2.cpp kernel_avx512bw.cpp cpu_x86.cpp)
  list(TRANSFORM avx2_isa PREPEND -m OUTPUT_VARIABLE avx2_flags)
  list(TRANSFORM avx512bw_isa PREPEND -m OUTPUT_VARIABLE avx512bw_flags)
  string(JOIN "," avx2_names ${avx2_isa})
  string(JOIN "," avx512bw_names ${avx512bw_isa})
  target_compile_definitions(ewhflex_kernels PRIVATE
    EWHFLEX_AVX2_ISA="${avx2_names}" EWHFLEX_AVX512BW_ISA="${avx512bw_names}")
  set(kernel_rows avx512bw avx2)  # best first
  set_source_files_properties(kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "${avx2_flags}")
  # GCC 12 warns falsely (-Wmaybe-uninitialized) inside its own AVX-512 headers (GCC PR
  # 105593); at -O0 its avx512bw blend macros reject xsimd batches, so that TU is always
  # optimised.
  set_source_files_properties(kernel_avx512bw.cpp PROPERTIES COMPILE_OPTIONS
    "${avx512bw_flags};-Wno-uninitialized;-Wno-maybe-uninitialized;$<$<CONFIG:Debug>:-O2>")
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  # Advanced SIMD is part of the AArch64 baseline: the NEON kernel needs no flag, and its
  # check (cpu_aarch64.cpp) verifies the fp and asimd capabilities the kernel relies on.
  target_sources(ewhflex_kernels PRIVATE kernel_neon64.cpp cpu_aarch64.cpp)
  target_compile_definitions(ewhflex_kernels PRIVATE EWHFLEX_NEON64_ISA="fp,asimd")
  set(kernel_rows neon64)
endif()

# The table's rows, best first and the reference last: each kernel_<name>.cpp defines its row
# <name>_kernel, and kernel_table.cpp lists them in this order (the choice of "best" is the
# first available one).
list(APPEND kernel_rows reference)
list(TRANSFORM kernel_rows APPEND _kernel)
string(JOIN "," kernel_rows ${kernel_rows})
set_property(SOURCE kernel_table.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  EWHFLEX_KERNEL_ROWS=${kernel_rows})
