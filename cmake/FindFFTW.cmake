# FFTW 3 has no CMake config on Debian. Defines
#   FFTW::Double   libfftw3
#   FFTW::Threads  libfftw3_threads (links FFTW::Double); never link the _omp variant too:
#                  both define the same symbols.
#   FFTW::MPI      libfftw3_mpi, where installed (for a later slab decomposition).
find_path(FFTW_INCLUDE_DIR fftw3.h)
find_library(FFTW_DOUBLE_LIBRARY NAMES fftw3)
find_library(FFTW_THREADS_LIBRARY NAMES fftw3_threads)
find_library(FFTW_MPI_LIBRARY NAMES fftw3_mpi)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(FFTW REQUIRED_VARS FFTW_DOUBLE_LIBRARY FFTW_THREADS_LIBRARY FFTW_INCLUDE_DIR)
if(FFTW_FOUND AND NOT TARGET FFTW::Double)
  add_library(FFTW::Double UNKNOWN IMPORTED)
  set_target_properties(FFTW::Double PROPERTIES
    IMPORTED_LOCATION "${FFTW_DOUBLE_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${FFTW_INCLUDE_DIR}")
  add_library(FFTW::Threads UNKNOWN IMPORTED)
  set_target_properties(FFTW::Threads PROPERTIES
    IMPORTED_LOCATION "${FFTW_THREADS_LIBRARY}"
    INTERFACE_LINK_LIBRARIES FFTW::Double)
  if(FFTW_MPI_LIBRARY)
    add_library(FFTW::MPI UNKNOWN IMPORTED)
    set_target_properties(FFTW::MPI PROPERTIES
      IMPORTED_LOCATION "${FFTW_MPI_LIBRARY}"
      INTERFACE_LINK_LIBRARIES FFTW::Double)
  endif()
endif()
mark_as_advanced(FFTW_INCLUDE_DIR FFTW_DOUBLE_LIBRARY FFTW_THREADS_LIBRARY FFTW_MPI_LIBRARY)
