# cmake -DFILE=x.png -P check_png_rgba.cmake: fails unless FILE is a PNG whose pixels carry alpha
# (colour type 6, RGBA, in the IHDR chunk right after the signature).
if(NOT EXISTS "${FILE}")
  message(FATAL_ERROR "${FILE} was not written")
endif()
file(READ "${FILE}" signature LIMIT 8 HEX)
file(READ "${FILE}" colour_type OFFSET 25 LIMIT 1 HEX)
if(NOT signature STREQUAL "89504e470d0a1a0a" OR NOT colour_type STREQUAL "06")
  message(FATAL_ERROR "${FILE} is not an RGBA PNG (signature ${signature}, colour type ${colour_type})")
endif()
message(STATUS "${FILE}: RGBA PNG")
