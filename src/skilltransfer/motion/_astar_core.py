"""The A* inner loop, compiled with numba (voxel indices are flat C-order ids)."""

from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True)
def _push(keys, vals, size, key, val):
    if size == keys.size:
        new_keys = np.empty(keys.size * 2)
        new_vals = np.empty(vals.size * 2, np.int64)
        new_keys[:size] = keys[:size]
        new_vals[:size] = vals[:size]
        keys, vals = new_keys, new_vals
    i = size
    keys[i], vals[i] = key, val
    while i > 0:
        p = (i - 1) // 2
        if keys[p] <= keys[i]:
            break
        keys[p], keys[i] = keys[i], keys[p]
        vals[p], vals[i] = vals[i], vals[p]
        i = p
    return keys, vals, size + 1


@numba.njit(cache=True)
def _pop(keys, vals, size):
    key, val = keys[0], vals[0]
    size -= 1
    keys[0], vals[0] = keys[size], vals[size]
    i = 0
    while True:
        left, right, small = 2 * i + 1, 2 * i + 2, i
        if left < size and keys[left] < keys[small]:
            small = left
        if right < size and keys[right] < keys[small]:
            small = right
        if small == i:
            break
        keys[small], keys[i] = keys[i], keys[small]
        vals[small], vals[i] = vals[i], vals[small]
        i = small
    return key, val, size


@numba.njit(cache=True)
def astar_core(passable, penalty, nx, ny, nz, start, goal, res, max_expansions):
    """(parent array, expansions, reached) of an A* search from ``start`` to ``goal``."""
    n = nx * ny * nz
    best = np.full(n, np.inf)
    parent = np.full(n, -1, np.int64)
    closed = np.zeros(n, np.bool_)
    gx, gy, gz = goal // (ny * nz), (goal // nz) % ny, goal % nz
    keys = np.empty(1 << 14)
    vals = np.empty(1 << 14, np.int64)
    size = 0
    best[start] = 0.0
    sx, sy, sz = start // (ny * nz), (start // nz) % ny, start % nz
    h0 = np.sqrt((sx - gx) ** 2 + (sy - gy) ** 2 + (sz - gz) ** 2) * res
    keys, vals, size = _push(keys, vals, size, h0, start)
    expanded = 0
    while size > 0:
        _, cur, size = _pop(keys, vals, size)
        if closed[cur]:
            continue
        if cur == goal:
            return parent, expanded, True
        closed[cur] = True
        expanded += 1
        if expanded > max_expansions:
            return parent, expanded, False
        cx, cy, cz = cur // (ny * nz), (cur // nz) % ny, cur % nz
        for dx in range(-1, 2):
            x = cx + dx
            if x < 0 or x >= nx:
                continue
            for dy in range(-1, 2):
                y = cy + dy
                if y < 0 or y >= ny:
                    continue
                for dz in range(-1, 2):
                    z = cz + dz
                    if (dx == 0 and dy == 0 and dz == 0) or z < 0 or z >= nz:
                        continue
                    nid = (x * ny + y) * nz + z
                    if not passable[nid] or closed[nid]:
                        continue
                    c = best[cur] + np.sqrt(dx * dx + dy * dy + dz * dz) * res + penalty[nid]
                    if c < best[nid]:
                        best[nid] = c
                        parent[nid] = cur
                        h = np.sqrt((x - gx) ** 2 + (y - gy) ** 2 + (z - gz) ** 2) * res
                        keys, vals, size = _push(keys, vals, size, c + h, nid)
    return parent, expanded, False
