# Every library comes from a Debian 12 package (scripts/debian-packages.txt). Found once here.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(OpenMesh REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(nanoflann REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(Torch REQUIRED)

# Data-parallel training (nets/distributed): c10d's Gloo backend needs the gloo headers
# (libgloo-dev); NCCL is used only where libtorch is a CUDA build that ships ProcessGroupNCCL
# (a CUDA libtorch from pytorch.org; Debian's is CPU-only and builds without it).
find_path(GLOO_INCLUDE_DIR gloo/algorithm.h)
if(NOT GLOO_INCLUDE_DIR)
  message(FATAL_ERROR "gloo headers not found: install libgloo-dev (scripts/debian-packages.txt)")
endif()
if(TORCH_CUDA_LIBRARIES AND EXISTS "${TORCH_INSTALL_PREFIX}/include/torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp")
  add_compile_definitions(DTF_WITH_NCCL)
  message(STATUS "dtf: distributed training on CUDA uses NCCL")
endif()
