# What a run loads (docs/performance.md, "Start-up"): --help and a PNG render load only the C
# library and, in builds that keep it shared, the C++ runtime; OpenImageIO comes in through its
# module (scenes/image_files/oiio_module.h) only when an EXR is written, Draco and meshoptimizer
# through theirs (scenes/model/input/mesh_codecs.h) only for a compressed file. The dynamic loader says
# what it loads when LD_DEBUG=libs is set (glibc's ld.so(8)): each "calling init: PATH" line is
# one library it loaded and initialised. Timings are not tested here: they are benchmarks.
source "$(dirname "$0")/common.bash"

# loaded ARGS...: runs rasterkit ARGS under LD_DEBUG=libs; prints the base names of the loaded
# libraries, one a line (the executable's own line has no "calling init").
loaded() {
  LD_DEBUG=libs "$RK" "$@" 2>&1 >/dev/null | sed -n 's|.*calling init: ||p' | xargs -rn1 basename | sort -u
}

# The libraries every run may need: the C library and the loader, libm, the C++ runtime (shared
# only in sanitizer builds, which link it dynamically) and the sanitizer runtimes themselves.
everyday='^(ld-linux-x86-64\.so\.2|libc\.so\.6|libm\.so\.6|libstdc\+\+\.so\.6|libgcc_s\.so\.1|lib[a-z]*san\.so\.[0-9]+)$'

libraries=$(loaded --help)
checks=$((checks + 1))
grep -q '^libc\.so\.6$' <<<"$libraries" || fail "--help: LD_DEBUG=libs named no libc; cannot judge: $libraries"
unexpected=$(grep -Ev "$everyday" <<<"$libraries")
checks=$((checks + 1))
[ -z "$unexpected" ] || fail "--help loads libraries it does not need: $unexpected"

libraries=$(loaded render --scene basic --size 32x32 --out "$SCRATCH/basic.png")
expect_file "$SCRATCH/basic.png" "PNG render"
unexpected=$(grep -Ev "$everyday" <<<"$libraries")
checks=$((checks + 1))
[ -z "$unexpected" ] || fail "a PNG render loads libraries it does not need: $unexpected"

# The counter-check: writing an EXR does load the module and OpenImageIO, so the method sees them.
libraries=$(loaded render --scene basic --size 32x32 --out "$SCRATCH/basic.exr")
expect_file "$SCRATCH/basic.exr" "EXR render"
checks=$((checks + 1))
grep -q '^rasterkit_oiio\.so$' <<<"$libraries" || fail "an EXR render did not load rasterkit_oiio.so: $libraries"
checks=$((checks + 1))
grep -q '^libOpenImageIO\.so' <<<"$libraries" || fail "an EXR render did not load OpenImageIO: $libraries"

# Compressed meshes load the mesh codecs module and Draco only when a file needs them: a plain
# glTF render loads neither, a Draco file both.
libraries=$(loaded render --model "$TESTS/data/compressed/sphere.glb" --size 32x32 --out "$SCRATCH/sphere.png")
expect_file "$SCRATCH/sphere.png" "plain glTF render"
checks=$((checks + 1))
! grep -Eq '^(rasterkit_mesh_codecs\.so|libdraco\.so|libmeshoptimizer\.so)' <<<"$libraries" ||
  fail "a render of an uncompressed glTF loads the mesh codecs: $libraries"
libraries=$(loaded render --model "$TESTS/data/compressed/sphere_draco.glb" --size 32x32 --out "$SCRATCH/draco.png")
expect_file "$SCRATCH/draco.png" "Draco render"
checks=$((checks + 1))
grep -q '^rasterkit_mesh_codecs\.so$' <<<"$libraries" || fail "a Draco render did not load rasterkit_mesh_codecs.so: $libraries"
checks=$((checks + 1))
grep -q '^libdraco\.so' <<<"$libraries" || fail "a Draco render did not load libdraco: $libraries"

# What the executable names itself (what ldd lists before following dependencies).
needed=$(readelf -d "$RK" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
checks=$((checks + 1))
[ -n "$needed" ] || fail "readelf found no NEEDED entries in $RK"
unexpected=$(grep -Ev "$everyday" <<<"$needed")
checks=$((checks + 1))
[ -z "$unexpected" ] || fail "the executable links libraries not every run needs: $unexpected"

finish
