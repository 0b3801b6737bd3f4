add_subdirectory(log)
add_subdirectory(render)
add_subdirectory(logcheck)
add_subdirectory(logger)
