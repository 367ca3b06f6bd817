"""Controllers for the Python tests: plain ones, and each kind of bad one."""

import math
import time


class Straight:
    def __init__(self, speed_mps=0.3):
        if speed_mps <= 0:
            raise ValueError("speed_mps must be positive")
        self.speed = speed_mps

    def reset(self, info):
        self.info = info

    def command(self, frame):
        return (self.speed, 0.0) if frame.delivered else None


class MutatesDepth(Straight):
    """Writes into every frame it gets: the simulator must not notice."""

    def command(self, frame):
        if frame.depth is not None:
            frame.depth[:] = 0.25
        return super().command(frame)


class Raises(Straight):
    def command(self, frame):
        if frame.time_s > 0.2:
            raise KeyError("no such wall")
        return super().command(frame)


class ReturnsNaN(Straight):
    def command(self, frame):
        return (math.nan, 0.0) if frame.time_s > 0.2 else super().command(frame)


class ReturnsText(Straight):
    def command(self, frame):
        return "forward" if frame.time_s > 0.2 else super().command(frame)


class Sleeps(Straight):
    def command(self, frame):
        if frame.time_s > 0.2:
            time.sleep(0.6)
        return super().command(frame)
