find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(Common)
add_subdirectory(Core)
