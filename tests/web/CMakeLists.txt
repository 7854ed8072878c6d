# The web package (web/) in Debian's headless Chromium against seamless-play's frames, its errors and its
# demo page (web_test.mjs; the node modules are tests/gltf's). Needs the package, the baker and seamless-play.
if(NOT TARGET seamless_web_package OR NOT TARGET seamless-bake OR NOT TARGET seamless-play)
  return()
endif()
add_test(NAME web.browser
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_web_test.sh $<TARGET_FILE:seamless-bake> $<TARGET_FILE:seamless-play>
          ${SEAMLESS_WEB_PACKAGE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(web.browser PROPERTIES TIMEOUT 300 LABELS browser)
