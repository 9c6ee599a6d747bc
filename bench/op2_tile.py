#!/usr/bin/python3
"""op2_tile.py -- a larger spacecraft for measuring `gmss run` (issue 20):
copy a little-endian 32-bit OP2 with every OEF1X data record's entries
repeated T times (element ids eid + k * step for copy k, step the power of 10 above
every id), in
16386-word pieces.  Everything else is copied byte for byte.

    /usr/bin/python3 bench/op2_tile.py IN.op2 OUT.op2 T

The walk: Fortran blocks [n][n bytes][n]; a record group is the markers
-k 1 f, then (word count, block) pieces; a data record of OEF1X is a group
whose pieces hold a whole number of num_wide-word entries (num_wide from
the header record before it, word 10); a table name is the 2-word
record after a 0 marker.  Not a reader: it trusts IN (made
by gmss itself, e.g. `gmss demo`'s newsc_modes.op2).
"""
import struct
import sys

import numpy as np

PIECE = 16386


def blocks(b):
    p = 0
    while p + 4 <= len(b):
        n = struct.unpack_from("<i", b, p)[0]
        yield p, p + 4, n
        p += 8 + n


def main():
    src, dst, tiles = sys.argv[1], sys.argv[2], int(sys.argv[3])
    b = open(src, "rb").read()
    out = open(dst, "wb")
    bl = list(blocks(b))
    i, at, table, num_wide, nrec = 0, 0, "", 0, 0
    prev_marks = []
    while i < len(bl):
        p, d, n = bl[i]
        if n == 8 and prev_marks[-2:] == [0, 2]:  # a table name record
            table = b[d:d + 8].decode("latin-1").strip()
        if n == 4:
            prev_marks.append(struct.unpack_from("<i", b, d)[0])
            i += 1
            continue
        # a payload block: the group's markers are -k 1 f, then its count
        if table == "OEF1X" and len(prev_marks) >= 4 and n == 146 * 4:
            num_wide = struct.unpack_from("<i", b, d + 9 * 4)[0]
        elif table == "OEF1X" and num_wide and n > 0 and n % (num_wide * 4) == 0 \
                and n != 146 * 4 and len(prev_marks) >= 4 and prev_marks[-3] == 1:
            # gather the record's pieces (consecutive count, block pairs)
            data = bytearray(b[d:d + n])
            j = i + 1
            while j + 1 < len(bl) and bl[j][2] == 4 and bl[j + 1][2] > 4 and \
                    struct.unpack_from("<i", b, bl[j][1])[0] > 0 and \
                    bl[j + 1][2] % 4 == 0 and \
                    struct.unpack_from("<i", b, bl[j][1])[0] * 4 == bl[j + 1][2]:
                data += b[bl[j + 1][1]:bl[j + 1][1] + bl[j + 1][2]]
                j += 2
            cnt_pos = bl[i - 1][0]  # the word-count marker of the first piece
            out.write(b[at:cnt_pos])
            ent = num_wide * 4
            ne = len(data) // ent
            a = np.frombuffer(bytes(data), dtype="<i4").reshape(ne, num_wide)
            t = np.tile(a, (tiles, 1))
            step = 10 ** len(str(int((a[:, 0] // 10).max())))  # > every eid
            if (step * tiles) * 10 + 1 >= 2**31:
                sys.exit("op2_tile: element ids too large for %d copies" % tiles)
            eid = t[:, 0] // 10 + np.repeat(np.arange(tiles) * step, ne)
            t[:, 0] = eid * 10 + 1
            words = t.tobytes()
            nw = len(words) // 4
            q = 0
            while q < nw:
                m = min(PIECE, nw - q)
                out.write(struct.pack("<iii", 4, m, 4))
                out.write(struct.pack("<i", m * 4))
                out.write(words[q * 4:(q + m) * 4])
                out.write(struct.pack("<i", m * 4))
                q += m
            at = bl[j - 1][0] + 8 + bl[j - 1][2]
            nrec += 1
            i = j
            prev_marks = []
            continue
        prev_marks = []
        i += 1
    out.write(b[at:])
    out.close()
    print(f"{dst}: {nrec} OEF1X data records x {tiles} copies")


if __name__ == "__main__":
    main()
