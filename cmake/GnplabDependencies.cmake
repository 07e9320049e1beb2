# Every dependency comes from a Debian 12 package; none is vendored or downloaded.
# A missing one stops configure with the package to install (tools/setup.sh installs all).

function(gnplab_missing what package)
  message(FATAL_ERROR
    "gnplab: ${what} was not found.\n"
    "Install the Debian package '${package}':  apt-get install ${package}\n"
    "(or run tools/setup.sh, which installs every dependency).")
endfunction()

find_package(box2d 2.4 CONFIG QUIET)
if(NOT TARGET box2d::box2d)
  gnplab_missing("Box2D 2.4 (C++ API)" libbox2d-dev)
endif()

find_package(Eigen3 3.3 CONFIG QUIET)
if(NOT TARGET Eigen3::Eigen)
  gnplab_missing("Eigen 3" libeigen3-dev)
endif()

find_package(yaml-cpp CONFIG QUIET)
if(NOT TARGET yaml-cpp)
  gnplab_missing("yaml-cpp" libyaml-cpp-dev)
endif()

find_package(CLI11 2.1 CONFIG QUIET)
if(NOT TARGET CLI11::CLI11)
  gnplab_missing("CLI11" libcli11-dev)
endif()

find_package(nlohmann_json 3.10 CONFIG QUIET)
if(NOT TARGET nlohmann_json::nlohmann_json)
  gnplab_missing("nlohmann-json" nlohmann-json3-dev)
endif()

find_package(PkgConfig QUIET)
if(NOT PKG_CONFIG_FOUND)
  gnplab_missing("pkg-config" pkg-config)
endif()

# The renderer's libraries: only for pictures (GNPLAB_WITH_RENDER=OFF builds without them).
if(GNPLAB_WITH_RENDER)
  find_package(PNG QUIET)
  if(NOT TARGET PNG::PNG)
    gnplab_missing("libpng" libpng-dev)
  endif()

  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
  if(NOT OSMESA_FOUND)
    gnplab_missing("OSMesa (off-screen Mesa)" libosmesa6-dev)
  endif()

  pkg_check_modules(GVC QUIET IMPORTED_TARGET libgvc)
  if(NOT GVC_FOUND)
    gnplab_missing("Graphviz (libgvc, drawing GNP graphs)" libgraphviz-dev)
  endif()

  pkg_check_modules(FREETYPE QUIET IMPORTED_TARGET freetype2)
  if(NOT FREETYPE_FOUND)
    gnplab_missing("FreeType (the figures' text)" libfreetype-dev)
  endif()
  pkg_check_modules(FONTCONFIG QUIET IMPORTED_TARGET fontconfig)
  if(NOT FONTCONFIG_FOUND)
    gnplab_missing("fontconfig (finding the figures' font)" libfontconfig-dev)
  endif()
endif()

find_package(OpenMP QUIET)
if(NOT OpenMP_CXX_FOUND)
  gnplab_missing("OpenMP" libgomp1)
endif()

if(GNPLAB_WITH_MPI AND NOT MPI_CXX_FOUND)
  gnplab_missing("MPI (or configure with -DGNPLAB_WITH_MPI=OFF)" libopenmpi-dev)
endif()

# The Python package: Debian's interpreter first (Debian's pybind11, numpy and pytest are installed
# for it; a python3 earlier on PATH, a pyenv one, has none of them), unless one is named.
if(GNPLAB_WITH_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module QUIET)
  if(NOT Python3_Development.Module_FOUND)
    gnplab_missing("Python 3's headers (for the Python package; or configure with -DGNPLAB_WITH_PYTHON=OFF)" python3-dev)
  endif()
  find_package(pybind11 2.10 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    gnplab_missing("pybind11 (for the Python package; or configure with -DGNPLAB_WITH_PYTHON=OFF)" pybind11-dev)
  endif()
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE GNPLAB_NUMPY_MISSING OUTPUT_QUIET ERROR_QUIET)
  if(GNPLAB_NUMPY_MISSING)
    gnplab_missing("numpy for ${Python3_EXECUTABLE}" python3-numpy)
  endif()
endif()

if(GNPLAB_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  if(NOT TARGET GTest::gtest_main)
    gnplab_missing("GoogleTest" libgtest-dev)
  endif()
  # fuzzylite is the test oracle of the fuzzy engine (FLL round trip); never linked into gnplab.
  pkg_check_modules(FUZZYLITE QUIET IMPORTED_TARGET fuzzylite)
  if(NOT FUZZYLITE_FOUND)
    gnplab_missing("fuzzylite (test oracle)" libfuzzylite-dev)
  endif()
endif()

if(GNPLAB_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG QUIET)
  if(NOT TARGET benchmark::benchmark)
    gnplab_missing("Google Benchmark" libbenchmark-dev)
  endif()
endif()
