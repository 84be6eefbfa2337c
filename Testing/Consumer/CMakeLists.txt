# A VTK application of its own that uses the installed module, as the README tells:
# built against an install of this project by Testing/Consumer/test_consumer.py.
cmake_minimum_required(VERSION 3.18)
project(JitterCorrectionConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(JitterCorrection 1 REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonExecutionModel)

add_executable(correct-take CorrectTake.cxx)
target_link_libraries(correct-take PRIVATE JitterCorrection::Filters JitterCorrection::IO VTK::CommonCore
  VTK::CommonExecutionModel)
