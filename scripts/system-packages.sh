# Sourced by scripts/test.sh and ./driveby.sh: installs the Debian packages a
# fresh machine lacks. libclang-dev: bindgen in fmi-sys (importer side only);
# libfontconfig1-dev, pkg-config: plotters' font lookup at build time;
# fonts-dejavu-core: a TrueType font for the figures' labels.
# valgrind: the memcheck run of the test command. libtbb12: Ecos (ecospy),
# one of the standard masters the fmpy tests run.
need=()
for p in libclang-dev libfontconfig1-dev pkg-config fonts-dejavu-core valgrind libtbb12; do
  dpkg -s "$p" >/dev/null 2>&1 || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  echo "installing ${need[*]}" >&2
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
fi
