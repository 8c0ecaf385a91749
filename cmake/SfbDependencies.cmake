# Finds the Debian packages sfb builds on (scripts/setup.sh installs them).

# HDF5: the serial library. Installing VTK pulls in the MPI build too, and Debian's
# alternatives then point the generic hdf5.pc at it; h5cc stays the serial wrapper.
set(HDF5_PREFER_PARALLEL FALSE)
if(NOT HDF5_C_COMPILER_EXECUTABLE AND EXISTS /usr/bin/h5cc)
  set(HDF5_C_COMPILER_EXECUTABLE /usr/bin/h5cc)
endif()
find_package(HDF5 REQUIRED COMPONENTS C CXX HL)
if(HDF5_IS_PARALLEL)
  message(FATAL_ERROR
    "HDF5 resolved to a parallel (MPI) build (${HDF5_C_LIBRARIES}). sfb needs the serial "
    "library: install libhdf5-dev and point HDF5_C_COMPILER_EXECUTABLE at its h5cc.")
endif()
foreach(lib IN LISTS HDF5_C_LIBRARIES)
  if(lib MATCHES "openmpi|mpich")
    message(FATAL_ERROR "HDF5 library ${lib} is an MPI build; sfb needs the serial libhdf5.")
  endif()
endforeach()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(ZLIB REQUIRED)  # the plots' PNG writer (libhdf5-dev brings zlib1g-dev)

find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

# Only the VTK modules the exporters and the renderer use: none of them links HDF5, so the
# serial HDF5 above is the only one in a process.
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOImage FiltersSources
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType)
find_package(X11 REQUIRED)  # the renderer checks that DISPLAY opens before VTK tries it

if(SFB_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  # GCC's code runs on LLVM's OpenMP runtime (libomp, which implements GCC's GOMP interface)
  # when it is there. libgomp makes a futex system call at every region's start and end and
  # at every barrier: 2.1 us per empty region on the 2-core virtual machine, 0.4 us with
  # libomp, and the gas step has 14 regions (docs/gas.md "Threads").
  set(SFB_OPENMP_RUNTIME "llvm" CACHE STRING "OpenMP runtime of a GCC build: llvm or gnu")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND SFB_OPENMP_RUNTIME STREQUAL "llvm")
    file(GLOB llvm_lib_dirs /usr/lib/llvm-*/lib)
    find_library(SFB_LIBOMP NAMES omp HINTS ${llvm_lib_dirs})
    get_target_property(omp_libs OpenMP::OpenMP_CXX INTERFACE_LINK_LIBRARIES)
    list(TRANSFORM omp_libs REPLACE ".*/libgomp\\.so$" "${SFB_LIBOMP}" OUTPUT_VARIABLE llvm_libs)
    if(SFB_LIBOMP AND NOT llvm_libs STREQUAL omp_libs)
      set_target_properties(OpenMP::OpenMP_CXX PROPERTIES INTERFACE_LINK_LIBRARIES "${llvm_libs}")
      message(STATUS "OpenMP runtime: ${SFB_LIBOMP}")
    elseif(SFB_LIBOMP)
      message(STATUS "OpenMP runtime: libgomp (no libgomp.so among ${omp_libs} to replace)")
    else()
      message(STATUS "OpenMP runtime: libgomp (LLVM's libomp not found: apt-get install libomp-dev)")
    endif()
  endif()
endif()
