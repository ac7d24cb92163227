add_subdirectory(slamnav)
