# cmake -DFILE=x.png -P check_png.cmake: fails unless FILE exists and starts with the PNG signature.
if(NOT EXISTS "${FILE}")
  message(FATAL_ERROR "${FILE} was not written")
endif()
file(READ "${FILE}" signature LIMIT 8 HEX)
if(NOT signature STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "${FILE} is not a PNG (starts with ${signature})")
endif()
