#!/usr/bin/env python3
"""Asterisk's English prompts as an eval-speech set (docs/model-evaluation.md, "A second human voice").

Writes OUT/ast.files (one WAV per line) and OUT/ast.transcription (Sphinx transcription lines,
"words (stem)") for the prompts of four words or more whose words are all in PocketSphinx's
en-us dictionary. Needs asterisk-core-sounds-en-wav (the 8 kHz recordings) and
asterisk-core-sounds-en (its core-sounds-en.txt.gz of texts).

    tools/asterisk-prompts.py OUT
    parley-cli eval-speech $(sed 's/^/--audio /' OUT/ast.files) \\
        --transcript OUT/ast.transcription --skip-unaligned
"""
import gzip
import os
import re
import sys

SOUNDS = "/usr/share/asterisk/sounds/en_US_f_Allison"
TEXTS = "/usr/share/doc/asterisk-core-sounds-en/core-sounds-en.txt.gz"
DICTIONARY = "/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict"


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    for path in (SOUNDS, TEXTS, DICTIONARY):
        if not os.path.exists(path):
            sys.exit(f"{path} is missing (apt-get install asterisk-core-sounds-en-wav pocketsphinx-en-us)")
    with open(DICTIONARY, encoding="utf-8", errors="ignore") as f:
        known = {line.split()[0].split("(")[0] for line in f if line.strip()}
    files, lines = [], []
    with gzip.open(TEXTS, "rt", encoding="utf-8", errors="ignore") as f:
        for line in f:
            if ":" not in line or line.startswith(";"):
                continue
            stem, text = (part.strip() for part in line.split(":", 1))
            wav = os.path.join(SOUNDS, stem + ".wav")
            # Bracketed texts describe tones; prompts in subfolders are letters and digits.
            if "[" in text or "/" in stem or not os.path.exists(wav):
                continue
            words = re.sub(r"[^a-zA-Z' ]", " ", text).lower().split()
            if len(words) < 4 or not all(w in known for w in words):
                continue
            files.append(wav)
            lines.append(" ".join(words) + f" ({stem})")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "ast.files"), "w") as f:
        f.write("\n".join(files) + "\n")
    with open(os.path.join(out, "ast.transcription"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"{len(files)} prompts in {out}/ast.files and {out}/ast.transcription")


if __name__ == "__main__":
    main()
