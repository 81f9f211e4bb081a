#!/usr/bin/env bash
# The committed meshes of models/anatomy/ are what tools/anatomy_meshes.py
# writes: regenerated into a scratch folder, byte for byte the same.
# Usage: anatomy_meshes_test.sh BUILD/vfsim SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/check.sh"
/usr/bin/python3 "$src/tools/anatomy_meshes.py" --out "$work/meshes"
check "the script ran" test $? -eq 0
for f in bone_block canal organ_sphere organ_ellipsoid; do
  check "$f.stl is the script's" cmp -s "$work/meshes/$f.stl" "$src/models/anatomy/$f.stl"
done
/usr/bin/python3 "$src/tools/anatomy_meshes.py" --out "$work/one" --sphere-triangles 10000 --name s.stl
check "a 10 k sphere: about 10 000 triangles" /usr/bin/python3 -c "
import struct, sys; n = struct.unpack('<I', open('$work/one/s.stl', 'rb').read()[80:84])[0]; sys.exit(not 9000 < n < 11000)"
echo "$passes passed, $fails failed"
exit $((fails > 0))
