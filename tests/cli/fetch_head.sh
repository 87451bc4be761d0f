# scenes/fetch-lee-perry-smith.sh, offline: with --from pointing at the shared copy of the head it
# puts the four files, byte for byte, into the destination; a corrupted or missing source file
# gives a message naming it, exit 1 and no file (and leaves an earlier good copy as it was).
# Skipped when the shared copy (../shared/assets/lee-perry-smith/) is absent.
. "$(dirname "$0")/lib.bash"
shared="$MEDUSA_SHARED/assets/lee-perry-smith"
fetch="$MEDUSA_SOURCE/scenes/fetch-lee-perry-smith.sh"
files="LeePerrySmith.glb Map-COL.jpg Infinite-Level_02_Tangent_SmoothUV.jpg LICENSE.txt"
if [ ! -f "$shared/LeePerrySmith.glb" ]; then
    echo "skipped: $shared is absent (the shared assets are not part of the repository)"
    exit 77
fi

bash "$fetch" --from "$shared" --to "$WORK/out/lee-perry-smith" || fail "fetch from $shared exited $?"
for f in $files; do
    cmp -s "$shared/$f" "$WORK/out/lee-perry-smith/$f" || fail "$f was not copied byte for byte"
    grep -q "$(sha256sum "$shared/$f" | cut -d' ' -f1)" "$fetch" || fail "the script does not list $f's SHA-256"
done
bash "$fetch" --from "file://$shared/" --to "$WORK/url/lee-perry-smith" || fail "fetch from file://$shared/ exited $?"
cmp -s "$shared/LeePerrySmith.glb" "$WORK/url/lee-perry-smith/LeePerrySmith.glb" || fail "file:// fetch differs"

# A corrupted source file: named in the message, nothing written, nothing temporary left.
cp -r "$shared" "$WORK/bad" && chmod -R u+w "$WORK/bad"
printf 'X' | dd of="$WORK/bad/Map-COL.jpg" bs=1 seek=1000 conv=notrunc status=none
expect_exit 1 "Map-COL.jpg.*SHA-256" "$WORK/dest/lee-perry-smith" -- bash "$fetch" --from "$WORK/bad" --to "$WORK/dest/lee-perry-smith"
ls -A "$WORK/dest" | grep -q . && fail "a failed fetch left $(ls -A "$WORK/dest") in $WORK/dest"
expect_exit 1 "SHA-256" - -- bash "$fetch" --from "$WORK/bad" --to "$WORK/out/lee-perry-smith"
cmp -s "$shared/Map-COL.jpg" "$WORK/out/lee-perry-smith/Map-COL.jpg" || fail "a failed fetch changed an earlier good copy"

# A missing source file and a source that is neither a folder nor a URL.
cp "$shared/Map-COL.jpg" "$WORK/bad/Map-COL.jpg" && rm "$WORK/bad/LICENSE.txt"
expect_exit 1 "LICENSE.txt" "$WORK/dest/lee-perry-smith" -- bash "$fetch" --from "$WORK/bad" --to "$WORK/dest/lee-perry-smith"
expect_exit 1 "no such folder" "$WORK/dest/lee-perry-smith" -- bash "$fetch" --from "$WORK/nowhere" --to "$WORK/dest/lee-perry-smith"
finish
