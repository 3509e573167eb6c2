# The README's library example (tests/cli runs it as example.quickstart).
add_executable(sinew_quickstart quickstart.cpp)
target_link_libraries(sinew_quickstart PRIVATE sinew::io)
