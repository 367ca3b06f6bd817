#!/usr/bin/python3
"""A trial's bag read with Debian's python3-rosbag, as rqt_bag and rosbag play would read it.

Usage: trial_bag_python_test.py CORRIDOR_SIM SOURCE_DIR. Records a 2 s trial with `run --bag`,
then checks each topic's type and count, that every topic's stamps strictly increase, the frame
ids, and that the tf chain resolves the camera in odom (and base_link in map) at every frame's
stamp. Debian's own /usr/bin/python3: another python on PATH does not see Debian's modules.
"""
import math
import os
import subprocess
import sys
import tempfile

import rosbag

EXPECTED_TYPES = {
    "/tf": "tf2_msgs/TFMessage",
    "/camera/depth/image_raw": "sensor_msgs/Image",
    "/camera/depth/camera_info": "sensor_msgs/CameraInfo",
    "/camera/depth/points": "sensor_msgs/PointCloud2",
    "/odom": "nav_msgs/Odometry",
    "/cmd_vel": "geometry_msgs/Twist",
    "/ground_truth/pose": "geometry_msgs/PoseStamped",
    "/corridor/local_map": "nav_msgs/OccupancyGrid",
    "/corridor/skirting_lines": "visualization_msgs/MarkerArray",
    "/corridor/nd": "visualization_msgs/MarkerArray",
}
FRAME_IDS = {
    "/camera/depth/image_raw": "camera_depth_optical_frame",
    "/camera/depth/camera_info": "camera_depth_optical_frame",
    "/camera/depth/points": "camera_depth_optical_frame",
    "/odom": "odom",
    "/ground_truth/pose": "map",
    "/corridor/local_map": "odom",
}
POINTS_EVERY = 3


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def record(exe, source, folder):
    scenario = os.path.join(folder, "short.yaml")
    with open(scenario, "w") as f:
        f.write("name: short\nworld: %s/worlds/paper_corridor.yaml\n"
                "robot: %s/worlds/robots/pioneer2at.yaml\n"
                "lighting: %s/scenarios/lighting/night.yaml\nkinect: {resolution: qvga}\n"
                "start: {x_m: 1, y_m: -0.65}\nsuccess: {time_limit_s: 2}\n" % (source, source, source))
    bag = os.path.join(folder, "trial.bag")
    run = subprocess.run([exe, "run", scenario, "--bag", bag, "--bag-points-every",
                          str(POINTS_EVERY)], capture_output=True, text=True)
    if run.returncode not in (0, 1) or not os.path.exists(bag):
        fail("run --bag exited %d: %s" % (run.returncode, run.stdout + run.stderr))
    return bag


def multiply(a, b):
    """Compose two (translation, quaternion x y z w) transforms: a * b."""
    (ta, qa), (tb, qb) = a, b
    x1, y1, z1, w1 = qa
    x2, y2, z2, w2 = qb
    q = (w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
         w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2, w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2)
    # rotate tb by qa: qa * (tb, 0) * conj(qa)
    vx, vy, vz = tb
    ix = w1 * vx + y1 * vz - z1 * vy
    iy = w1 * vy + z1 * vx - x1 * vz
    iz = w1 * vz + x1 * vy - y1 * vx
    iw = -x1 * vx - y1 * vy - z1 * vz
    r = (ix * w1 - iw * x1 - iy * z1 + iz * y1, iy * w1 - iw * y1 - iz * x1 + ix * z1,
         iz * w1 - iw * z1 - ix * y1 + iy * x1)
    return (tuple(r[k] + ta[k] for k in range(3)), q)


def check(bag_path):
    bag = rosbag.Bag(bag_path)
    info = bag.get_type_and_topic_info()
    types = {topic: t.msg_type for topic, t in info.topics.items()}
    if types != EXPECTED_TYPES:
        fail("topics and types %s" % types)
    frames = info.topics["/camera/depth/image_raw"].message_count
    if frames < 30:
        fail("only %d frames" % frames)
    for topic, t in info.topics.items():
        expected = -(-frames // POINTS_EVERY) if topic == "/camera/depth/points" else frames
        if t.message_count != expected:
            fail("%s has %d messages, not %d" % (topic, t.message_count, expected))
    stamps = {}
    edges = {}
    for topic, msg, t in bag.read_messages():
        if topic == "/tf":
            for e in msg.transforms:
                tr, q = e.transform.translation, e.transform.rotation
                edges.setdefault(e.header.stamp, {})[(e.header.frame_id, e.child_frame_id)] = (
                    (tr.x, tr.y, tr.z), (q.x, q.y, q.z, q.w))
            stamp = msg.transforms[0].header.stamp
        elif topic in ("/cmd_vel",):
            stamp = t
        elif topic.startswith("/corridor/") and topic != "/corridor/local_map":
            stamp = msg.markers[0].header.stamp
            if any(m.header.frame_id != "base_link" for m in msg.markers):
                fail("%s: a marker outside base_link" % topic)
        else:
            stamp = msg.header.stamp
            if msg.header.frame_id != FRAME_IDS[topic]:
                fail("%s: frame %s" % (topic, msg.header.frame_id))
        if topic == "/odom" and msg.child_frame_id != "base_link":
            fail("/odom: child frame %s" % msg.child_frame_id)
        if topic == "/camera/depth/image_raw" and (msg.encoding != "16UC1" or msg.step != 2 * msg.width):
            fail("depth image %s, step %d" % (msg.encoding, msg.step))
        if topic in stamps and not stamp > stamps[topic][-1]:
            fail("%s: stamp %s after %s" % (topic, stamp, stamps[topic][-1]))
        stamps.setdefault(topic, []).append(stamp)
    for stamp in stamps["/camera/depth/image_raw"]:
        at = edges.get(stamp, {})
        try:
            camera_in_odom = multiply(at[("odom", "base_link")],
                                      at[("base_link", "camera_depth_optical_frame")])
            base_in_map = multiply(at[("map", "odom")], at[("odom", "base_link")])
        except KeyError as missing:
            fail("at %s no tf edge %s" % (stamp, missing))
        for pose in (camera_in_odom, base_in_map):
            if not all(math.isfinite(v) for v in pose[0] + pose[1]):
                fail("at %s a non-finite transform" % stamp)
            if abs(sum(v * v for v in pose[1]) - 1.0) > 1e-9:
                fail("at %s a quaternion that is not a rotation" % stamp)
        # The camera sits at the mount's height above the floor of odom.
        if abs(camera_in_odom[0][2] - 0.39) > 1e-9:
            fail("at %s the camera is %.6f m above odom's floor" % (stamp, camera_in_odom[0][2]))
    print("%d frames: every topic, type, count, frame id and stamp as expected; tf resolves" % frames)


def main():
    exe, source = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as folder:
        check(record(exe, source, folder))


if __name__ == "__main__":
    main()
