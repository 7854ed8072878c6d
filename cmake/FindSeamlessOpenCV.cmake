# Finds the three OpenCV modules the offline tool uses (core, imgproc, imgcodecs). Debian's split
# libopencv-*-dev packages ship no OpenCVConfig.cmake (only the libopencv-dev meta package, which pulls
# every module), so the headers and libraries are located directly. Defines SeamlessOpenCV::OpenCV.
find_path(SEAMLESS_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
foreach(module core imgproc imgcodecs)
  find_library(SEAMLESS_OPENCV_${module}_LIBRARY opencv_${module})
  list(APPEND SEAMLESS_OPENCV_LIBRARIES ${SEAMLESS_OPENCV_${module}_LIBRARY})
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SeamlessOpenCV DEFAULT_MSG SEAMLESS_OPENCV_INCLUDE_DIR
  SEAMLESS_OPENCV_core_LIBRARY SEAMLESS_OPENCV_imgproc_LIBRARY SEAMLESS_OPENCV_imgcodecs_LIBRARY)
if(SeamlessOpenCV_FOUND AND NOT TARGET SeamlessOpenCV::OpenCV)
  add_library(SeamlessOpenCV::OpenCV INTERFACE IMPORTED)
  set_target_properties(SeamlessOpenCV::OpenCV PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${SEAMLESS_OPENCV_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${SEAMLESS_OPENCV_LIBRARIES}")
endif()
