"""Checks a bag written by wmr-nav-ros with the independent rosbags library.

Usage: python3 rosbags_check.py BAG EXPECT.json

EXPECT.json holds {"topics": {name: [type, count]}, "last_odom": [x, y, yaw],
"map_size": [width, height]}. For every message the script deserialises the CDR bytes twice:
with rosbags' own ROS 2 Jazzy type store, and with a type store built only from the ros2msg
schema embedded in the bag; the two must agree, and re-serialising with rosbags must give the
bag's bytes back. Prints one line per failure and exits 1 if there was any.
"""

import json
import math
import sys
from pathlib import Path

from rosbags.rosbag2 import Reader
from rosbags.typesys import Stores, get_types_from_msg, get_typestore


def yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def same(a, b):
    """Deep equality of two deserialised messages (from different type stores)."""
    if hasattr(a, '__dataclass_fields__'):
        return all(same(getattr(a, f), getattr(b, f)) for f in a.__dataclass_fields__)
    if hasattr(a, 'tolist'):
        a = a.tolist()
    if hasattr(b, 'tolist'):
        b = b.tolist()
    if isinstance(a, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and math.isnan(a):
        return isinstance(b, float) and math.isnan(b)
    return a == b


def main():
    bag, expect = Path(sys.argv[1]), json.loads(Path(sys.argv[2]).read_text())
    jazzy = get_typestore(Stores.ROS2_JAZZY)
    failures = []
    with Reader(bag) as reader:
        found = {c.topic: c for c in reader.connections}
        for topic, (ty, count) in expect['topics'].items():
            c = found.get(topic)
            if c is None:
                failures.append(f'missing topic {topic}')
            elif (c.msgtype, c.msgcount) != (ty, count):
                failures.append(f'{topic}: {c.msgtype} x {c.msgcount}, expected {ty} x {count}')
        embedded = get_typestore(Stores.EMPTY)
        for c in reader.connections:
            embedded.register(get_types_from_msg(c.msgdef.data, c.msgtype))
            if c.msgdef.format.name != 'MSG':
                failures.append(f'{c.topic}: schema format {c.msgdef.format}')
        last_odom, last_map, checked = None, None, 0
        for c, t, raw in reader.messages():
            ours = embedded.deserialize_cdr(raw, c.msgtype)
            theirs = jazzy.deserialize_cdr(raw, c.msgtype)
            if not same(ours, theirs):
                failures.append(f'{c.topic} at {t}: embedded schema and Jazzy types disagree')
            again = bytes(jazzy.serialize_cdr(theirs, c.msgtype))
            if again != bytes(raw):
                failures.append(f'{c.topic} at {t}: rosbags re-serialises to other bytes')
            if c.topic == '/odom':
                last_odom = theirs
            if c.topic == '/map':
                last_map = theirs
            checked += 1
    if 'last_odom' in expect:
        x, y, th = expect['last_odom']
        p = last_odom.pose.pose
        got = (p.position.x, p.position.y, yaw(p.orientation))
        if max(abs(got[0] - x), abs(got[1] - y), abs(math.remainder(got[2] - th, math.tau))) > 1e-9:
            failures.append(f'last /odom pose {got}, expected {(x, y, th)}')
    if 'map_size' in expect:
        size = [last_map.info.width, last_map.info.height]
        if size != expect['map_size']:
            failures.append(f'/map size {size}, expected {expect["map_size"]}')
    for f in failures[:20]:
        print(f)
    print(f'rosbags checked {checked} messages on {len(expect["topics"])} topics: '
          f'{len(failures)} failures')
    sys.exit(1 if failures else 0)


if __name__ == '__main__':
    main()
