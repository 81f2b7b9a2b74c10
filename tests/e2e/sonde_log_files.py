#!/usr/bin/env python3
"""Writes a sonde's log as YSI software exports it, from a capture of its RS-232
output (a simulated survey's sonde.sfcap): the same readings, with the sonde clock's
date and time, as a KorEXO CSV export (UTF-16LE with a byte-order mark, its
preamble and unit-in-name header) or an EcoWatch CSV export (names and units lines,
m/d/y dates). Layouts: docs/ysi-sonde.md §4.

usage: sonde_log_files.py SONDE.sfcap OUT.csv korexo|ecowatch [--clock-error S]
"""
import datetime
import struct
import sys

MAGIC = b"SFCAP1\n\0"

# 6-series column (name, unit) -> the header field each export writes for it.
KOREXO = {("Temp", "C"): "Temp \u00b0C", ("SpCond", "uS/cm"): "SpCond \u00b5S/cm",
          ("ODOsat", "%"): "ODO % sat", ("ODO", "mg/L"): "ODO mg/L", ("pH", ""): "pH",
          ("Turbid+", "NTU"): "Turbid+ NTU", ("Depth", "meters"): "Depth m",
          ("Battery", "volts"): "Battery V"}
ECOWATCH = {("Temp", "C"): ("Temp", "C"), ("SpCond", "uS/cm"): ("SpCond", "uS"),
            ("ODOsat", "%"): ("ODOSat", "%"), ("ODO", "mg/L"): ("ODO", "mg/L"),
            ("pH", ""): ("pH", ""), ("Turbid+", "NTU"): ("Turbid+", "NTU"),
            ("Depth", "meters"): ("Depth", "meters"), ("Battery", "volts"): ("Battery", "volts")}


def capture_text(path):
    data = open(path, "rb").read()
    if not data.startswith(MAGIC):
        sys.exit(f"{path}: not a .sfcap capture")
    i, chunks = len(MAGIC), []
    while i < len(data):
        _, length = struct.unpack_from("<qI", data, i)
        i += 12
        chunks.append(data[i:i + length])
        i += length
    return b"".join(chunks).decode("ascii")


def readings(text):
    """The header's columns after Date and Time, and (clock time, value texts) per line."""
    lines = [l for l in text.replace("\r", "").split("\n") if l.strip()]
    names, units = lines[0].split(), lines[1].split()
    # Fixed width: pH's unit is blank; pair names and units by where they end.
    ends = [lines[0].index(n, (lines[0].index(names[k - 1]) + len(names[k - 1])) if k else 0) + len(n)
            for k, n in enumerate(names)]
    unit_of = {}
    pos = 0
    for u in units:
        start = lines[1].index(u, pos)
        end = start + len(u)
        pos = end
        column = next(k for k, e in enumerate(ends) if end <= e)
        unit_of[column] = u
    columns = [(names[k], unit_of.get(k, "")) for k in range(2, len(names))]
    rows = []
    for line in lines[3:]:
        f = line.split()
        t = datetime.datetime.strptime(f[0] + " " + f[1], "%y/%m/%d %H:%M:%S")
        rows.append((t, f[2:]))
    return columns, rows


def korexo(columns, rows):
    mean = ",".join("0" for _ in columns)
    out = ["sep=,", "KorEXO MEASUREMENT DATA FILE EXPORT", "",
           f"FILE CREATED:,{rows[-1][0]:%m/%d/%Y %I:%M:%S %p}", "",
           f",,,MEAN VALUE:,{mean}", f",,,STANDARD DEVIATION:,{mean}", "",
           ",,,SENSOR SERIAL NUMBER:," + ",".join("26A100001" for _ in columns),
           "Date (MM/DD/YYYY),Time (HH:mm:ss),Time (Fract. Sec),Site Name," +
           ",".join(KOREXO[c] for c in columns)]
    for t, values in rows:
        out.append(f"{t:%m/%d/%Y},{t:%H:%M:%S},0.0,," + ",".join(values))
    return b"\xff\xfe" + ("\r\n".join(out) + "\r\n").encode("utf-16-le")


def ecowatch(columns, rows):
    quoted = lambda fields: ",".join(f'"{f}"' for f in fields)
    out = [quoted(["Date", "Time"] + [ECOWATCH[c][0] for c in columns]),
           quoted(["m/d/y", "hh:mm:ss"] + [ECOWATCH[c][1] for c in columns])]
    for t, values in rows:
        out.append(f"{t:%m/%d/%y},{t:%H:%M:%S}," + ",".join(values))
    return ("\r\n".join(out) + "\r\n").encode("ascii")


def main():
    args = sys.argv[1:]
    clock_error = 0.0
    if "--clock-error" in args:
        k = args.index("--clock-error")
        clock_error = float(args[k + 1])
        del args[k:k + 2]
    source, target, layout = args
    columns, rows = readings(capture_text(source))
    shift = datetime.timedelta(seconds=clock_error)
    rows = [(t + shift, v) for t, v in rows]
    open(target, "wb").write(korexo(columns, rows) if layout == "korexo" else ecowatch(columns, rows))


if __name__ == "__main__":
    main()
