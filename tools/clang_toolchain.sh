# Sourced by tools/check_sanitizers.sh and tools/fuzz.sh: clang 14 with its sanitizer and
# libFuzzer runtimes and LLVM's OpenMP (libomp, with the Archer tool for ThreadSanitizer),
# installed from Debian when missing.
PACKAGES=(clang-14 libclang-rt-14-dev libomp-14-dev)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "gnplab: installing ${missing[*]}" >&2
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
CLANG_CMAKE_ARGS=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14)
ARCHER=/usr/lib/llvm-14/lib/libarcher.so
