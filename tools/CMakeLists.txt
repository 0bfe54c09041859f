# The figures are drawn by Debian's python3 when there is one: a pyenv or venv python3 first
# on PATH may lack matplotlib (or be another program), so PATH is not searched at run time.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python that runs tools/plot.py")
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)

add_executable(ewhflex ewhflex_main.cpp cli_support.cpp plotter.cpp stop_signals.cpp)
target_link_libraries(ewhflex PRIVATE ewhflex_engine CLI11::CLI11 TBB::tbb fmt::fmt)
target_compile_definitions(ewhflex PRIVATE EWHFLEX_PYTHON="${Python3_EXECUTABLE}")
