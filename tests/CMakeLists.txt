include(GoogleTest)
add_subdirectory(io)
