# Packaging: install, find_package, add_subdirectory, FetchContent and the .deb, checked from a consumer project (tests/consumer).
