#!/usr/bin/env bash
# Builds the C# binding (bindings/csharp) and tests/csharp/MeoTests.cs with Mono's mcs and runs
# them under mono against this build's libmeo (its folder on LD_LIBRARY_PATH, found through the
# binding's Meo.dll.config). Skips (77) only when mcs or mono is not installed.
set -euo pipefail
src=$1 out=$2 libdir=$3
for tool in mcs mono; do
  command -v "$tool" >/dev/null || { echo "csharp binding test: $tool not installed (apt-get install mono-mcs mono-runtime)"; exit 77; }
done
mkdir -p "$out"
mcs -nologo -warnaserror -target:library -out:"$out/Meo.dll" "$src"/bindings/csharp/Meo/*.cs
cp "$src/bindings/csharp/Meo.dll.config" "$out/Meo.dll.config"
mcs -nologo -r:"$out/Meo.dll" -out:"$out/MeoTests.exe" "$src/tests/csharp/MeoTests.cs"
export LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
exec mono --debug "$out/MeoTests.exe"
