add_executable(ewhflex ewhflex_main.cpp)
target_link_libraries(ewhflex PRIVATE ewhflex_engine CLI11::CLI11 TBB::tbb)
