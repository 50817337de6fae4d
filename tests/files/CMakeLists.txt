# test_files: files/ on its own: staged files, unique temporaries, folder swaps, and
# what a write that fails half-way (a file-size limit standing in for a full disk)
# leaves behind.
has_add_test(test_files test_atomic_files.cpp)
target_link_libraries(test_files PRIVATE has_files)
