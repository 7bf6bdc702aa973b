#!/usr/bin/env bash
# check_package.sh BUILD_DIR [CPACK]: packs the existing build with CPack into a temporary folder,
# unpacks the .deb and checks that it holds what an installed VeneerPrep needs (both programs,
# the sample data, the desktop entry, the icon, the project file type, the shared-library
# dependencies), then runs the unpacked veneerprep-cli on the unpacked sample scan and margin.
# Any missing piece fails with a message naming it.
set -euo pipefail
build="$1"
cpack="${2:-cpack}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

"$cpack" -G DEB --config "$build/CPackConfig.cmake" -B "$work/out" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log" >&2; fail "cpack could not build the package"; }
mapfile -t debs < <(find "$work/out" -maxdepth 1 -name 'veneerprep_*.deb')
((${#debs[@]} == 1)) || fail "expected one veneerprep_*.deb in the cpack output, found ${#debs[@]}"
deb="${debs[0]}"
root="$work/root"
dpkg-deb -x "$deb" "$root"

for f in usr/bin/veneerprep usr/bin/veneerprep-cli; do
  [ -x "$root/$f" ] || fail "$f is missing or not executable"
done
data="usr/share/veneerprep/data"
scan="$data/incisor_cbct_openfulljaw_p26_fdi11"
for f in "$scan.stl" "$scan.margin.csv" "$scan.calibration.json" "$scan.SOURCE.md" \
  "$data/README.md" usr/share/applications/veneerprep.desktop \
  usr/share/icons/hicolor/scalable/apps/veneerprep.svg usr/share/mime/packages/veneerprep.xml \
  usr/share/doc/veneerprep/copyright; do
  [ -s "$root/$f" ] || fail "$f is missing or empty"
done
# Every file of data/ ships, each scan with its licence record.
source_dir="$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt")"
for f in "$source_dir"/data/*; do
  cmp -s "$f" "$root/$data/$(basename "$f")" || fail "$data/$(basename "$f") differs or is missing"
done
for stl in "$root/$data"/*.stl; do
  [ -s "${stl%.stl}.SOURCE.md" ] || fail "$(basename "$stl") ships without its .SOURCE.md"
done
# No test or benchmark program is installed.
extra="$(find "$root/usr/bin" -type f ! -name veneerprep ! -name veneerprep-cli)"
[ -z "$extra" ] || fail "unexpected programs in usr/bin: $extra"

desktop-file-validate "$root/usr/share/applications/veneerprep.desktop" ||
  fail "veneerprep.desktop does not pass desktop-file-validate"
grep -q '^MimeType=.*application/x-veneerprep-project;' \
  "$root/usr/share/applications/veneerprep.desktop" ||
  fail "veneerprep.desktop does not open application/x-veneerprep-project"
grep -q '<mime-type type="application/x-veneerprep-project">' \
  "$root/usr/share/mime/packages/veneerprep.xml" || fail "the MIME XML lacks the project type"
grep -q '<glob pattern="\*.vprep"/>' "$root/usr/share/mime/packages/veneerprep.xml" ||
  fail "the MIME XML does not match *.vprep"
# The freedesktop database compiles the type and maps *.vprep to it.
mkdir -p "$work/mime/packages"
cp "$root/usr/share/mime/packages/veneerprep.xml" "$work/mime/packages/"
update-mime-database "$work/mime" >/dev/null 2>&1 || fail "update-mime-database rejects veneerprep.xml"
grep -q '^[0-9]*:application/x-veneerprep-project:\*\.vprep$' "$work/mime/globs2" ||
  fail "the compiled MIME database does not map *.vprep to application/x-veneerprep-project"
grep -q '<svg' "$root/usr/share/icons/hicolor/scalable/apps/veneerprep.svg" ||
  fail "the icon is not an SVG"

[ "$(dpkg-deb -f "$deb" Package)" = veneerprep ] || fail "the package is not named veneerprep"
depends="$(dpkg-deb -f "$deb" Depends)"
echo "Depends: $depends"
for lib in libqt5widgets5 libqt5gui5 libqt5core5a libosmesa6 libpng16 libserialport libstdc++6 \
  libc6; do
  grep -q "$lib" <<<"$depends" || fail "Depends does not name $lib"
done

cli="$root/usr/bin/veneerprep-cli"
info="$("$cli" info "$root/$scan.stl" --json)" || fail "veneerprep-cli info failed on the unpacked scan"
echo "info: $info"
grep -Eq '"vertices": *[1-9][0-9]*' <<<"$info" || fail "info reports no vertices"
grep -Eq '"faces": *[1-9][0-9]*' <<<"$info" || fail "info reports no faces"
grep -q '"closed": *true' <<<"$info" || fail "info does not find the unpacked scan closed"
# The installed program on the installed scan reports what the built one does on data/.
built_cli="$build/src/cli/veneerprep-cli"
[ "$info" = "$("$built_cli" info "$source_dir/data/$(basename "$scan").stl" --json)" ] ||
  fail "the unpacked info differs from the build tree's"
segment="$("$cli" segment "$root/$scan.stl" --margin "$root/$scan.margin.csv" \
  -o "$work/regions.ply" --json)" || fail "veneerprep-cli segment failed on the unpacked scan"
echo "segment: $segment"
grep -Eq '"prep_faces": *[1-9][0-9]*' <<<"$segment" || fail "segment reports no prep_faces"
[ -s "$work/regions.ply" ] || fail "segment wrote no regions.ply"
prep_faces() { grep -Eo '"prep_faces": *[0-9]+' <<<"$1" | grep -Eo '[0-9]+$'; }
built_segment="$("$built_cli" segment "$source_dir/data/$(basename "$scan").stl" \
  --margin "$source_dir/data/$(basename "$scan").margin.csv" -o "$work/built_regions.ply" --json)"
[ "$(prep_faces "$segment")" = "$(prep_faces "$built_segment")" ] ||
  fail "the unpacked segment's prep_faces differ from the build tree's"
echo "package $(basename "$deb") checked"
