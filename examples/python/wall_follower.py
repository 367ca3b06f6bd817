"""A small reactive wall follower for corridor-sim: not the paper's method, a baseline to set
beside it.

Each frame it turns the depth image into points in the robot's frame (the camera's nominal
mount, 39 cm up and pitched down), keeps those between ankle and knee height (walls, skirting
and boxes, not the floor), and reads two numbers off them: how far the followed wall lies to the
side over the next metres, and how much free room is straight ahead. It steers to hold the wall
at `target_distance_m` and slows, then turns away from the wall, as the room ahead shrinks. It
keeps no map and no memory beyond the last command.
"""

import math

import numpy as np


class WallFollower:
    def __init__(self, target_distance_m=0.6, speed_mps=0.4, gain=1.2, stop_distance_m=0.7,
                 slow_distance_m=1.6, max_turn_radps=0.8, stride=4):
        if speed_mps <= 0 or target_distance_m <= 0 or stop_distance_m <= 0:
            raise ValueError("speed_mps, target_distance_m and stop_distance_m must be positive")
        if slow_distance_m <= stop_distance_m:
            raise ValueError("slow_distance_m must exceed stop_distance_m")
        self.target = target_distance_m
        self.speed = speed_mps
        self.gain = gain
        self.stop = stop_distance_m
        self.slow = slow_distance_m
        self.max_turn = max_turn_radps
        self.stride = int(stride)

    def reset(self, info):
        k, mount = info.intrinsics, info.mount
        u = np.arange(0, k.width, self.stride, dtype=np.float32)
        v = np.arange(0, k.height, self.stride, dtype=np.float32)
        self.ray_x = ((u - k.cx_px) / k.fx_px)[None, :]  # optical x (right) per unit depth
        self.ray_y = ((v - k.cy_px) / k.fy_px)[:, None]  # optical y (down) per unit depth
        self.cos_p, self.sin_p = math.cos(mount.pitch_down_rad), math.sin(mount.pitch_down_rad)
        self.height, self.forward0, self.left0 = mount.height_m, mount.forward_m, mount.lateral_m
        self.side = -1.0 if info.follow_side == "right" else 1.0  # the wall's side, as y's sign
        self.half_width = 0.35
        self.max_speed = min(self.speed, info.max_linear_mps)

    def _points(self, depth):
        z = depth[::self.stride, ::self.stride]
        x, y = self.ray_x * z, self.ray_y * z
        forward = z * self.cos_p - y * self.sin_p + self.forward0
        left = -x + self.left0
        up = self.height - z * self.sin_p - y * self.cos_p
        keep = np.isfinite(z) & (up > 0.06) & (up < 0.6)
        return forward[keep], left[keep]

    def command(self, frame):
        if frame.depth is None:
            return None  # the stream hung: say nothing, the drive's watchdog stops the robot
        forward, left = self._points(frame.depth)
        ahead = forward[(np.abs(left) < self.half_width) & (forward > 0.0)]
        room = float(ahead.min()) if ahead.size else math.inf
        beside = self.side * left[(forward > 0.4) & (forward < 2.5) & (self.side * left > 0.2)]
        if room < self.stop:
            return 0.0, -self.side * self.max_turn  # turn away from the wall on the spot
        v = self.max_speed * min(1.0, (room - self.stop) / (self.slow - self.stop))
        if beside.size:
            error = float(np.percentile(beside, 20)) - self.target  # > 0: too far from the wall
            w = self.side * self.gain * error
        else:
            w = self.side * 0.3  # no wall in view: drift towards where it should be
        return v, max(-self.max_turn, min(self.max_turn, w))
