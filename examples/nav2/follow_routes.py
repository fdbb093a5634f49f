#!/usr/bin/env python3
"""Drives Nav2 robots along an ``actmap run``'s schedule with ``nav2_simple_commander``.

    python3 follow_routes.py OUT_DIR [--robot NAME] [--namespace-prefix /] [--whole-routes]
                             [--resume-at T]

Reads ``OUT_DIR/schedule.json`` (map frame, seconds) and releases each robot's next pose at
its navigate segment's ``t0``, never before the robot reached the pose released before (a late
robot is held, the others keep to the schedule), so that the spacing the schedule keeps between
robots holds. At each actuate segment it says where the tool is switched on (``t0``, with the
goals) and off (``t1``): replace ``tool`` with your robot's service call. Robots without a
navigate segment (assigned no goals) are skipped: Nav2's waypoint follower rejects an empty
list. ``--whole-routes`` sends each robot its whole ``routes/<robot>.yaml`` at once instead
(the Nav2 RViz panel's waypoint format: ``waypoints: {waypoint0: {pose: [x, y, z],
orientation: [w, x, y, z]}, ...}``; waypoint0 is where the robot stands).

Resume. After a stop (a robot failed, the fleet was paused), ``actmap replan OUT_DIR --at T
--out NEW_DIR [--without ROBOT]`` plans what remains from where the robots are; run this script
on ``NEW_DIR``: its schedule starts at 0 from those poses, and its report.json's ``continues``
(printed at the start) names the run and time it continues. ``--resume-at T`` instead continues
the same folder from its time T without replanning (the whole team paused at T and resumes as
planned): what was due before T is dropped, each robot is first sent to where the schedule has it
at T (mid-drive: the end of its current drive; mid-stop: its tool on again), and the rest is
released T seconds earlier.

Everything but talking to the robots is plain Python (PyYAML and the standard library) and is
imported and tested without ROS; ``rclpy``, ``geometry_msgs`` and ``nav2_simple_commander`` are
imported only when the script runs against robots.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections import deque
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any, NamedTuple

import yaml

Pose = tuple[float, float, float, float, float, float, float]  # x, y, z, qw, qx, qy, qz


def read_route(path: str | Path) -> list[Pose]:
    """The poses of one route file, in file order (waypoint0, waypoint1, ...)."""
    data = yaml.safe_load(Path(path).read_text())
    if not isinstance(data, dict) or not isinstance(data.get("waypoints"), dict):
        raise ValueError(f"{path}: expected a mapping 'waypoints: {{waypoint0: ...}}'")
    out: list[Pose] = []
    for key, entry in data["waypoints"].items():
        try:
            x, y, z = (float(v) for v in entry["pose"])
            w, qx, qy, qz = (float(v) for v in entry["orientation"])
        except (KeyError, TypeError, ValueError) as err:
            raise ValueError(
                f"{path}: {key}: expected pose [x, y, z] and orientation [w, x, y, z]"
            ) from err
        out.append((x, y, z, w, qx, qy, qz))
    return out


def read_routes(out_dir: str | Path) -> dict[str, list[Pose]]:
    """Every robot's route under ``out_dir/routes``, by robot name."""
    return {p.stem: read_route(p) for p in sorted((Path(out_dir) / "routes").glob("*.yaml"))}


def whole_routes(out_dir: str | Path) -> dict[str, list[Pose]]:
    """Each robot's poses to follow at once (its route without waypoint0, where it stands);
    robots with nothing to follow are left out."""
    return {name: poses[1:] for name, poses in read_routes(out_dir).items() if poses[1:]}


def pose_fields(pose: Pose, frame: str = "map") -> dict:
    """The fields of a geometry_msgs/PoseStamped for ``pose`` (no ROS types needed)."""
    x, y, z, w, qx, qy, qz = pose
    return {"frame_id": frame, "position": (x, y, z), "orientation": (qx, qy, qz, w)}


def pose_at(x: float, y: float, yaw: float) -> Pose:
    """A pose on the floor at (x, y) facing ``yaw`` (radians from +x)."""
    return (x, y, 0.0, math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))


class Release(NamedTuple):
    """One thing to do at schedule time ``t`` for ``robot``: ``goto`` a pose (the end of a
    navigate segment), or switch the tool ``on`` / ``off`` (an actuate segment's start and end,
    with the goals it actuates)."""

    t: float
    robot: str
    kind: str  # "goto" | "tool_on" | "tool_off"
    pose: Pose | None = None
    goals: tuple[str, ...] = ()


def read_schedule(out_dir: str | Path) -> dict[str, list[dict[str, Any]]]:
    """The segments of ``out_dir/schedule.json`` by robot (map frame, seconds)."""
    path = Path(out_dir) / "schedule.json"
    data = json.loads(path.read_text())
    if data.get("frame") != "map" or not isinstance(data.get("robots"), dict):
        raise ValueError(f"{path}: expected {{'frame': 'map', 'robots': {{name: [...]}}}}")
    return data["robots"]


def releases(schedule: Mapping[str, list[Mapping[str, Any]]]) -> dict[str, list[Release]]:
    """Per robot, what to release when: each navigate segment's end pose at its ``t0`` (facing
    along the path's last piece), the tool on at an actuate segment's ``t0`` and off at its
    ``t1``. Wait segments need nothing: the next pose is simply released later. Robots with no
    navigate segment are left out (idle: nothing to send)."""
    out: dict[str, list[Release]] = {}
    for robot, segments in schedule.items():
        todo: list[Release] = []
        yaw = 0.0
        for seg in segments:
            path = [(float(x), float(y)) for x, y in seg["path"]]
            if seg["kind"] == "navigate" and path:
                for (xa, ya), (xb, yb) in zip(path, path[1:]):
                    if (xa, ya) != (xb, yb):
                        yaw = math.atan2(yb - ya, xb - xa)
                x, y = path[-1]
                todo.append(Release(float(seg["t0"]), robot, "goto", pose_at(x, y, yaw)))
            elif seg["kind"] == "actuate":
                goals = tuple(str(g) for g in seg.get("goals", ()))
                todo.append(Release(float(seg["t0"]), robot, "tool_on", goals=goals))
                todo.append(Release(float(seg["t1"]), robot, "tool_off", goals=goals))
        if any(r.kind == "goto" for r in todo):
            out[robot] = todo
    return out


def continuation(out_dir: str | Path) -> dict[str, Any] | None:
    """What the run in ``out_dir`` continues (report.json's ``continues``: ``out``, ``at_s``,
    ``done_goals``), None for a run planned from scratch."""
    path = Path(out_dir) / "report.json"
    if not path.is_file():
        return None
    value = json.loads(path.read_text()).get("continues")
    return value if isinstance(value, dict) else None


def resume_from(plan: Mapping[str, Iterable[Release]], at: float) -> dict[str, list[Release]]:
    """The releases of ``plan`` still to do when the schedule resumes at ``at``, on a clock
    that restarts at 0 then: a stop under way at ``at`` has its tool switched on again at once
    (and off when it was due), a drive under way is re-sent at once (its goto, at time 0),
    everything that ended before ``at`` is dropped."""
    out: dict[str, list[Release]] = {}
    for robot, todo in plan.items():
        todo = sorted(todo, key=lambda r: r.t)
        keep: list[Release] = []
        for i, release in enumerate(todo):
            ends = todo[i + 1].t if i + 1 < len(todo) else math.inf
            if release.t >= at or (release.kind != "tool_off" and ends > at):
                keep.append(release._replace(t=max(0.0, release.t - at)))
        if keep:
            out[robot] = keep
    return out


class Dispatcher:
    """The scheduler loop's state: per robot, its releases in order. ``due(now, busy)`` hands
    out those whose time has come, each only once the robot is no longer ``busy`` (still
    driving to the pose released before): a late robot is held back, the others are not."""

    def __init__(self, plan: Mapping[str, Iterable[Release]]) -> None:
        self._queues = {
            robot: deque(sorted(todo, key=lambda r: r.t)) for robot, todo in plan.items()
        }

    @property
    def done(self) -> bool:
        return not any(self._queues.values())

    def due(self, now: float, busy: Callable[[str], bool]) -> list[Release]:
        out = []
        for robot, queue in self._queues.items():
            while queue and queue[0].t <= now and not busy(robot):
                release = queue.popleft()
                out.append(release)
                if release.kind == "goto":
                    break  # the robot is busy again until it gets there
        return out


def run(
    plan: Mapping[str, Iterable[Release]],
    act: Callable[[Release, float], None],
    busy: Callable[[str], bool],
    clock: Callable[[], float] = time.monotonic,
    sleep: Callable[[float], None] = time.sleep,
    tick: float = 0.1,
) -> None:
    """The scheduler loop: calls ``act(release, now)`` for each release when it is due
    (schedule time from the loop's start), until every release was handed out."""
    dispatcher = Dispatcher(plan)
    start = clock()
    while not dispatcher.done:
        now = clock() - start
        for release in dispatcher.due(now, busy):
            act(release, now)
        sleep(tick)


def tool(release: Release, now: float) -> None:
    """Where the robot's tool is switched on or off: replace with its service call."""
    state = "on " if release.kind == "tool_on" else "off"
    late = f" ({now - release.t:+.1f} s)" if abs(now - release.t) > 0.5 else ""
    print(f"[{now:8.1f} s] {release.robot}: tool {state} {' '.join(release.goals)}{late}")


def to_pose_stamped(poses: list[Pose], navigator) -> list:  # pragma: no cover - needs ROS
    from geometry_msgs.msg import PoseStamped

    out = []
    for pose in poses:
        f = pose_fields(pose)
        msg = PoseStamped()
        msg.header.frame_id = f["frame_id"]
        msg.header.stamp = navigator.get_clock().now().to_msg()
        msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = f["position"]
        (
            msg.pose.orientation.x,
            msg.pose.orientation.y,
            msg.pose.orientation.z,
            msg.pose.orientation.w,
        ) = f["orientation"]
        out.append(msg)
    return out


def main(argv: list[str] | None = None) -> int:  # pragma: no cover - needs ROS
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir")
    parser.add_argument("--robot", action="append", help="only these robots")
    parser.add_argument("--namespace-prefix", default="/")
    parser.add_argument("--whole-routes", action="store_true", help="send whole routes at once")
    parser.add_argument("--resume-at", type=float, metavar="T", help="continue from time T")
    args = parser.parse_args(argv)
    continues = continuation(args.out_dir)
    if continues is not None:
        print(
            f"continuing {continues['out']} from {continues['at_s']} s: "
            f"{len(continues['done_goals'])} goals done before"
        )
    if args.whole_routes:
        plan: dict[str, Any] = whole_routes(args.out_dir)
    else:
        plan = releases(read_schedule(args.out_dir))
        if args.resume_at is not None:
            plan = resume_from(plan, args.resume_at)
    if args.robot:
        plan = {k: v for k, v in plan.items() if k in args.robot}
    import rclpy
    from nav2_simple_commander.robot_navigator import BasicNavigator

    rclpy.init()
    navigators = {}
    for name in plan:
        nav = BasicNavigator(namespace=f"{args.namespace_prefix}{name}")
        nav.waitUntilNav2Active()
        navigators[name] = nav
    if args.whole_routes:
        for name, poses in plan.items():
            navigators[name].followWaypoints(to_pose_stamped(poses, navigators[name]))
    else:

        def act(release: Release, now: float) -> None:
            if release.kind == "goto":
                nav = navigators[release.robot]
                nav.goToPose(to_pose_stamped([release.pose], nav)[0])
            else:
                tool(release, now)

        # isTaskComplete() spins the navigator's node: polling it drives the action clients.
        run(plan, act, lambda name: not navigators[name].isTaskComplete())
    while not all([nav.isTaskComplete() for nav in navigators.values()]):
        time.sleep(0.2)
    for name, nav in navigators.items():
        print(name, nav.getResult())
    rclpy.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
