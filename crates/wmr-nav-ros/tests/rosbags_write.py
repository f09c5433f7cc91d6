"""Writes rosbag2 bags with the independent rosbags library, for wmr-nav-ros to read.

Usage: python3 rosbags_write.py OUTDIR

Writes OUTDIR/mcap (MCAP storage, commands as geometry_msgs/TwistStamped), OUTDIR/mcap-zstd (the
same in zstd-compressed chunks), OUTDIR/mcap-file-zstd (the same with the whole file compressed,
which the reader refuses) and OUTDIR/sqlite3 (sqlite3 storage, commands as geometry_msgs/Twist,
stamped by receive time), each with /odom
(nav_msgs/Odometry, 20 Hz) and /cmd_vel (10 Hz, at other instants than the odometry) and /map
(two nav_msgs/OccupancyGrid, the second the one to read), plus OUTDIR/expect.json: the rows
t, v_cmd, omega_cmd, v, omega (commands held until the next, sampled at the odometry stamps,
t from the first odometry stamp) and the last map's cells (top row first; F, O, U).
"""

import json
import math
import sys
from pathlib import Path

import numpy as np
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.rosbag2.enums import CompressionFormat, CompressionMode
from rosbags.typesys import Stores, get_typestore

TS = get_typestore(Stores.ROS2_JAZZY)
T = TS.types
T0 = 1_700_000_000_000_000_000  # ns: an epoch-like start, as on a real robot


def stamp(ns):
    return T['builtin_interfaces/msg/Time'](sec=ns // 10**9, nanosec=ns % 10**9)


def header(ns, frame):
    return T['std_msgs/msg/Header'](stamp=stamp(ns), frame_id=frame)


def twist(v, w):
    v3 = T['geometry_msgs/msg/Vector3']
    return T['geometry_msgs/msg/Twist'](linear=v3(x=v, y=0.0, z=0.0), angular=v3(x=0.0, y=0.0, z=w))


def odometry(ns, v, w):
    g = 'geometry_msgs/msg/'
    pose = T[g + 'Pose'](position=T[g + 'Point'](x=0.1 * ns / 1e9 % 7, y=0.0, z=0.0),
                         orientation=T[g + 'Quaternion'](x=0.0, y=0.0, z=0.0, w=1.0))
    return T['nav_msgs/msg/Odometry'](
        header=header(ns, 'odom'), child_frame_id='base_link',
        pose=T[g + 'PoseWithCovariance'](pose=pose, covariance=np.zeros(36)),
        twist=T[g + 'TwistWithCovariance'](twist=twist(v, w), covariance=np.zeros(36)))


def grid(ns, values, width, height):
    g = 'geometry_msgs/msg/'
    origin = T[g + 'Pose'](position=T[g + 'Point'](x=-1.5, y=2.0, z=0.0),
                           orientation=T[g + 'Quaternion'](x=0.0, y=0.0, z=0.0, w=1.0))
    info = T['nav_msgs/msg/MapMetaData'](map_load_time=stamp(ns), resolution=0.25, width=width,
                                         height=height, origin=origin)
    return T['nav_msgs/msg/OccupancyGrid'](header=header(ns, 'map'), info=info,
                                           data=np.array(values, dtype=np.int8))


def streams():
    """Commands at 10 Hz from T0 + 7 ms; odometry at 20 Hz from T0 + 31 ms (a lagging plant)."""
    cmds = [(T0 + 7_000_000 + j * 100_000_000, 0.3 + 0.2 * math.sin(0.4 * j), 0.5 * math.cos(0.3 * j))
            for j in range(60)]
    odom, v, w = [], 0.0, 0.0
    for i in range(120):
        ns = T0 + 31_000_000 + i * 50_000_000
        held = [c for c in cmds if c[0] <= ns]
        if held:
            v += 0.3 * (held[-1][1] - v)
            w += 0.3 * (held[-1][2] - w)
        odom.append((ns, v, w))
    return cmds, odom


def expected_rows(cmds, odom):
    rows, t0 = [], odom[0][0]
    for ns, v, w in odom:
        held = [c for c in cmds if c[0] <= ns]
        if held:
            rows.append([(ns - t0) / 1e9, held[-1][1], held[-1][2], v, w])
    return rows


MAP_W, MAP_H = 4, 3
FIRST = [0] * (MAP_W * MAP_H)
LAST = [0, 100, -1, 30,   # ROS row 0: lowest y
        70, 0, 0, -1,
        100, 100, 10, 0]


def expected_cells():
    code = lambda v: 'U' if v < 0 else ('O' if v > 65 else ('F' if v < 25 else 'U'))
    rows = [LAST[r * MAP_W:(r + 1) * MAP_W] for r in range(MAP_H)]
    return ''.join(code(v) for row in reversed(rows) for v in row)


def write(path, storage, stamped, cmds, odom, compression=CompressionMode.NONE):
    writer = Writer(path, version=9, storage_plugin=storage)
    if compression != CompressionMode.NONE:
        writer.set_compression(compression, CompressionFormat.ZSTD)
    with writer as w:
        cmd_type = 'geometry_msgs/msg/TwistStamped' if stamped else 'geometry_msgs/msg/Twist'
        c_odom = w.add_connection('/odom', 'nav_msgs/msg/Odometry', typestore=TS)
        c_cmd = w.add_connection('/cmd_vel', cmd_type, typestore=TS)
        c_map = w.add_connection('/map', 'nav_msgs/msg/OccupancyGrid', typestore=TS)
        w.write(c_map, T0, TS.serialize_cdr(grid(T0, FIRST, MAP_W, MAP_H), 'nav_msgs/msg/OccupancyGrid'))
        for ns, v, om in cmds:
            msg = T[cmd_type](header=header(ns, 'base_link'), twist=twist(v, om)) if stamped else twist(v, om)
            # Stamped commands arrive 2 ms late: the reader must use their header stamps.
            w.write(c_cmd, ns + (2_000_000 if stamped else 0), TS.serialize_cdr(msg, cmd_type))
        for ns, v, om in odom:
            w.write(c_odom, ns + 1_000_000, TS.serialize_cdr(odometry(ns, v, om), 'nav_msgs/msg/Odometry'))
        last_ns = odom[-1][0]
        w.write(c_map, last_ns, TS.serialize_cdr(grid(last_ns, LAST, MAP_W, MAP_H), 'nav_msgs/msg/OccupancyGrid'))


def main():
    out = Path(sys.argv[1])
    cmds, odom = streams()
    write(out / 'mcap', StoragePlugin.MCAP, True, cmds, odom)
    write(out / 'sqlite3', StoragePlugin.SQLITE3, False, cmds, odom)
    write(out / 'mcap-zstd', StoragePlugin.MCAP, True, cmds, odom, CompressionMode.STORAGE)
    write(out / 'mcap-file-zstd', StoragePlugin.MCAP, True, cmds, odom, CompressionMode.FILE)
    expect = {'rows': expected_rows(cmds, odom), 'cells': expected_cells(),
              'map': {'width': MAP_W, 'height': MAP_H, 'resolution': 0.25, 'origin': [-1.5, 2.0]}}
    (out / 'expect.json').write_text(json.dumps(expect))
    print(f'rosbags wrote 4 bags with {len(odom)} odometry and {len(cmds)} command messages')


if __name__ == '__main__':
    main()
