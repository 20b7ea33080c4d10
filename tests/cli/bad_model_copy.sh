#!/usr/bin/env bash
# `bad_model_copy.sh SRC DEST FILE BYTES`: a copy of model folder SRC at DEST with FILE cut to its
# first BYTES bytes (a truncated download or an interrupted copy), for the bad-model checks.
set -eu
rm -rf "$2"
mkdir -p "$(dirname "$2")"
cp -r "$1" "$2"
head -c "$4" "$1/$3" > "$2/$3"
