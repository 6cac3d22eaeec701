# One test program per core folder, linked with that folder's library (and what its tests use).
foreach(dir base insole wire recording signal classify daily sim)
  add_subdirectory(${dir})
endforeach()
