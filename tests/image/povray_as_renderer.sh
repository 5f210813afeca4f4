#!/bin/sh
# Stands in for povtrace in the image tests by running POV-Ray 3.7 with the same command
# line (plus its quiet/no-display/8-bit-PNG switches), to check the harness itself:
#   cmake -DPOVTRACE_IMAGE_TEST_RENDERER=<repo>/tests/image/povray_as_renderer.sh ...
#   ctest -L image        -> every test must pass against the references
exec povray "$@" -D -V -GA +FN8 2>/dev/null
