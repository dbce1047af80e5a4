"""The benchmark scripts' reader: several `cmesh ... --json` objects concatenated on stdin, the fastest of them."""
import json
import sys


def fastest_run(stream=sys.stdin):
    """The object with the smallest timings_ms.total among those on `stream`."""
    text = stream.read()
    decoder, runs, i = json.JSONDecoder(), [], 0
    while i < len(text):
        if text[i].isspace():
            i += 1
            continue
        obj, i = decoder.raw_decode(text, i)
        runs.append(obj)
    return min(runs, key=lambda r: r["timings_ms"]["total"])
