#!/usr/bin/env bash
# Copies an OpenFAST source tree and points its ServoDyn at stc_tmdi's StrucCtrl:
#   openfast/patch_openfast.sh [--fix-only] OPENFAST_SRC PATCHED_SRC
# OPENFAST_SRC: a user's OpenFAST checkout (left untouched; tested with main at 2895884).
# PATCHED_SRC:  the copy to create or bring up to date.  The patched tree is prepared in a staging copy and
#               synced into PATCHED_SRC by sync_tree.py, which rewrites only the files whose contents changed:
#               copying the whole tree afresh would give every file a new timestamp (or, with cp -a, the
#               source's), so make would recompile all of OpenFAST after any change, or miss one.
# Both variants fix ServoDyn's linearization of the StCs (servodyn-linearization.patch: SrvD_CalcContStateDeriv
# did not pass its inputs to the StCs, so the linear model's dampers did not feel the structure).
# --fix-only: that fix alone, OpenFAST's own StrucCtrl kept (the reference build of the tests).
# In the copy, modules/servodyn builds our Fortran module (openfast/src/*.f90), the Fortran interface of the C
# core (csrc/fortran/*.f90) and the C core itself (csrc/src/*.c) into servodynlib instead of OpenFAST's
# StrucCtrl.f90, and OpenFAST's registry tool generates StrucCtrl_Types.f90 from openfast/StrucCtrl_Registry.txt
# at build time (the tool is built whatever GENERATE_TYPES says).  Nothing of OpenFAST is copied into this
# project: the edits below are made to the copy only.
set -euo pipefail
fix_only=0
if [ "${1:-}" = --fix-only ]; then fix_only=1; shift; fi
src=$(cd "$1" && pwd)
final=$2
here=$(cd "$(dirname "$0")/.." && pwd)
srvd=modules/servodyn

for f in CMakeLists.txt "$srvd/CMakeLists.txt" "$srvd/src/StrucCtrl.f90" modules/openfast-registry/CMakeLists.txt; do
    [ -f "$src/$f" ] || { echo "patch_openfast.sh: $src is not an OpenFAST tree ($f missing)" >&2; exit 1; }
done

mkdir -p "$final"
final=$(cd "$final" && pwd)
dst=$(mktemp -d "$(dirname "$final")/.patch_openfast.XXXXXX")
trap 'rm -rf "$dst"' EXIT
cp -a "$src/." "$dst/"

fix="$here/openfast/servodyn-linearization.patch"
if patch -s -f -R --dry-run -p1 -d "$dst" < "$fix" > /dev/null 2>&1; then
    echo "patch_openfast.sh: $src has ServoDyn's linearization fix already"
elif ! patch -s -f -p1 -d "$dst" < "$fix"; then
    echo "patch_openfast.sh: openfast/servodyn-linearization.patch does not apply to $src; patch by hand" >&2
    exit 1
fi
if [ $fix_only = 1 ]; then
    python3 "$here/openfast/sync_tree.py" "$dst" "$final"
    echo "patched copy of $src in $final (ServoDyn's linearization fix only)"
    exit 0
fi

# our registry replaces OpenFAST's (so a GENERATE_TYPES build of ServoDyn_Types reads ours too); OpenFAST's
# StrucCtrl and its generated types leave the copy so nothing can pick them up by mistake
cp "$here/openfast/StrucCtrl_Registry.txt" "$dst/$srvd/src/StrucCtrl_Registry.txt"
rm -f "$dst/$srvd/src/StrucCtrl.f90" "$dst/$srvd/src/StrucCtrl_Types.f90" "$dst/$srvd/src/StrucCtrl_Driver.f90"

# the registry tool, always
python3 - "$dst/CMakeLists.txt" <<'EOF'
import sys
path = sys.argv[1]
text = open(path).read()
old = "if(GENERATE_TYPES)\n  add_subdirectory(modules/openfast-registry)\nendif()"
if old not in text:
    sys.exit("patch_openfast.sh: the registry block of CMakeLists.txt is not OpenFAST's; patch by hand")
text = text.replace(old, "add_subdirectory(modules/openfast-registry)  # stc_tmdi: StrucCtrl_Types.f90 from our registry")
open(path, "w").write(text)
EOF

# servodynlib: our sources instead of StrucCtrl.f90, StrucCtrl_Types.f90 generated at build time
csrc=$(ls "$here"/csrc/src/*.c | sed 's/^/  /')
python3 - "$dst/$srvd/CMakeLists.txt" "$here" "$csrc" <<'EOF'
import sys
path, here, csrc = sys.argv[1], sys.argv[2], sys.argv[3]
text = open(path).read()
gen = "  generate_f90_types(src/StrucCtrl_Registry.txt ${CMAKE_CURRENT_LIST_DIR}/src/StrucCtrl_Types.f90)\n"
if gen not in text or "  src/StrucCtrl.f90\n" not in text:
    sys.exit("patch_openfast.sh: modules/servodyn/CMakeLists.txt is not OpenFAST's; patch by hand")
text = text.replace(gen, "")
ours = (f"# stc_tmdi: StrucCtrl from {here}\n"
        "generate_f90_types(src/StrucCtrl_Registry.txt ${CMAKE_CURRENT_LIST_DIR}/src/StrucCtrl_Types.f90)\n"
        f"set(STC_TMDI_DIR {here})\n"
        "set(STC_TMDI_SRCS\n"
        "  ${STC_TMDI_DIR}/csrc/fortran/stc_tmdi_c_types.f90\n"
        "  ${STC_TMDI_DIR}/csrc/fortran/stc_tmdi_c.f90\n"
        "  ${STC_TMDI_DIR}/openfast/src/stc_of_deck_lines.f90\n"
        "  ${STC_TMDI_DIR}/openfast/src/stc_of_deck.f90\n"
        "  ${STC_TMDI_DIR}/openfast/src/stc_of_bridge.f90\n"
        "  ${STC_TMDI_DIR}/openfast/src/stc_of_init.f90\n"
        "  ${STC_TMDI_DIR}/openfast/src/StrucCtrl.f90\n"
        f"{csrc}\n)\n"
        "\n")
text = text.replace("if (GENERATE_TYPES)", ours + "if (GENERATE_TYPES)", 1)
text = text.replace("  src/StrucCtrl.f90\n", "  ${STC_TMDI_SRCS}\n")
text = text.replace("target_link_libraries(servodynlib nwtclibs)",
                    "target_link_libraries(servodynlib nwtclibs m)\n"
                    "target_include_directories(servodynlib PRIVATE ${STC_TMDI_DIR}/csrc/include ${STC_TMDI_DIR}/csrc/src)\n"
                    "set_property(TARGET servodynlib PROPERTY C_STANDARD 11)")
open(path, "w").write(text)
EOF
# the TMDI's output channels (load at T, inerter force) in ServoDyn's channel tables
python3 "$here/openfast/patch_channels.py" "$dst/$srvd/src/ServoDyn_IO.f90"

# StrucCtrl_Types.f90 is generated into the source tree at build time: kept, so make need not regenerate it
python3 "$here/openfast/sync_tree.py" "$dst" "$final" --keep "$srvd/src/StrucCtrl_Types.f90"
echo "patched copy of $src in $final (StrucCtrl from $here)"
