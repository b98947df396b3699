"""Private network namespaces for the LCM tests, the soak and the network-fault runs.

Nothing here touches the host's network: every namespace is created by ``unshare -n`` (plus a
user namespace when not root), every address is a private 10.77.x.x inside them, and the LCM
multicast group is routed only to the namespace's own links.

* :func:`run_private` re-executes a Python script in a fresh namespace (``lo`` only).
* :func:`setup_loopback` (inside it) brings ``lo`` up and routes 224.0.0.0/4 to it; with
  ``ttl=0`` no datagram leaves the process' host namespace.
* :class:`Namespace` and :func:`two_hosts` (inside a private namespace, as its root) build the
  cross-host topology of the network-fault tests::

      station-ns  vs0 ──veth── vs1   wire-ns   vr1 ──veth── vr0  robot-ns
      10.77.1.1/24         10.77.1.2      10.77.2.2         10.77.2.1/24

  The wire namespace is the calling process' own; a userspace relay there
  (:mod:`vfo_py.netrelay`) forwards the multicast datagrams between vs1 and vr1 with delay, jitter,
  loss, reordering or a cut link. Where the kernel has ``sch_netem``, :func:`two_hosts` with
  ``direct=True`` joins the two namespaces by one veth pair instead and ``tc netem`` impairs it.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

# The LCM group of every vfo program; ttl=0 keeps a datagram on its host, ttl=1 lets it cross
# one link (the veth pairs of the two-host topology).
GROUP = "239.255.76.67"
PORT = 7667
URL_LOCAL = f"udpm://{GROUP}:{PORT}?ttl=0"
URL_LINK = f"udpm://{GROUP}:{PORT}?ttl=1"
# Receivers ask for a 4 MB socket buffer: a descheduled receiver would otherwise lose datagrams.
RECV_BUF = "&recv_buf_size=4194304"


def program(name: str) -> str:
    """Path of an installed vfo program (``VFO_BIN_DIR`` first, then PATH)."""
    bin_dir = os.environ.get("VFO_BIN_DIR")
    if bin_dir and (Path(bin_dir) / name).is_file():
        return str(Path(bin_dir) / name)
    found = shutil.which(name)
    if found is None:
        raise RuntimeError(f"{name} is not on PATH (pip install . installs it; or set VFO_BIN_DIR)")
    return found


def unshare_command() -> list[str]:
    """``unshare -n`` (root) or ``unshare -r -n`` (a user namespace in which we are root;
    Debian 12 allows unprivileged user namespaces), so ``ip link`` works for any user."""
    unshare = shutil.which("unshare")
    if unshare is None:
        raise RuntimeError("unshare (util-linux) is required to create a private network namespace")
    return [unshare, "-n"] if os.geteuid() == 0 else [unshare, "-r", "-n"]


def run_private(script: str | Path, args: list[str], *, timeout: float,
                capture: bool = True) -> subprocess.CompletedProcess:
    """Runs ``python script args…`` in a fresh network namespace and returns the finished process
    (stdout/stderr captured as text when `capture`)."""
    return subprocess.run([*unshare_command(), sys.executable, str(script), *args], capture_output=capture,
                          text=True, timeout=timeout, env=os.environ.copy())


def _ip(*args: str, ns: "Namespace | None" = None) -> None:
    cmd = ["ip", *args] if ns is None else ns.command(["ip", *args])
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: {proc.stderr.strip()}")


def setup_loopback() -> None:
    """Inside a private namespace: ``lo`` up and the multicast range routed to it."""
    _ip("link", "set", "lo", "up")
    _ip("route", "add", "224.0.0.0/4", "dev", "lo")


@dataclass
class Namespace:
    """A child network namespace held open by a sleeping process; programs enter it with
    ``nsenter``. Create it from a process that is root of its own namespace."""

    name: str
    holder: subprocess.Popen = field(repr=False)

    @classmethod
    def create(cls, name: str) -> "Namespace":
        # Run from a namespace in which we are root: a plain `unshare -n` (no new user namespace).
        holder = subprocess.Popen([unshare_command()[0], "-n", "sleep", "infinity"])
        ns = cls(name, holder)
        # The holder is in its namespace once its netns link differs from ours.
        own = os.readlink("/proc/self/ns/net")
        for _ in range(500):
            try:
                if os.readlink(f"/proc/{holder.pid}/ns/net") != own:
                    break
            except OSError:
                pass
            time.sleep(0.01)
        else:
            raise RuntimeError(f"namespace {name}: unshare did not start")
        _ip("link", "set", "lo", "up", ns=ns)
        return ns

    @property
    def pid(self) -> int:
        return self.holder.pid

    def command(self, args: list[str]) -> list[str]:
        """`args` run inside this namespace."""
        nsenter = shutil.which("nsenter")
        if nsenter is None:
            raise RuntimeError("nsenter (util-linux) is required for the two-host topology")
        return [nsenter, "-t", str(self.pid), "-n", *args]

    def popen(self, args: list[str], **kwargs) -> subprocess.Popen:
        return subprocess.Popen(self.command(args), **kwargs)

    def close(self) -> None:
        if self.holder.poll() is None:
            self.holder.send_signal(signal.SIGKILL)
        self.holder.wait(timeout=5)


@dataclass
class TwoHosts:
    """The station and robot namespaces and the wire-side interface names (see the module doc)."""

    station: Namespace
    robot: Namespace
    wire_station_if: str  # in the wire namespace, facing the station ("" when direct)
    wire_robot_if: str  # in the wire namespace, facing the robot ("" when direct)
    station_if: str
    robot_if: str

    def close(self) -> None:
        self.station.close()
        self.robot.close()


def _veth(a: str, b: str, ns_b: Namespace | None, ns_a: Namespace | None = None) -> None:
    _ip("link", "add", a, "type", "veth", "peer", "name", b)
    if ns_a is not None:
        _ip("link", "set", a, "netns", str(ns_a.pid))
    if ns_b is not None:
        _ip("link", "set", b, "netns", str(ns_b.pid))


def _address(ns: Namespace | None, dev: str, cidr: str, *, multicast_route: bool) -> None:
    _ip("addr", "add", cidr, "dev", dev, ns=ns)
    _ip("link", "set", dev, "up", ns=ns)
    if multicast_route:
        _ip("route", "add", "224.0.0.0/4", "dev", dev, ns=ns)


def two_hosts(*, direct: bool = False) -> TwoHosts:
    """Builds the topology of the module doc from inside a private namespace (the wire). With
    `direct`, one veth pair joins the station and robot namespaces (for ``tc netem``)."""
    station, robot = Namespace.create("station"), Namespace.create("robot")
    try:
        if direct:
            _veth("vs0", "vr0", robot, station)
            _address(station, "vs0", "10.77.1.1/24", multicast_route=True)
            _address(robot, "vr0", "10.77.1.2/24", multicast_route=True)
            return TwoHosts(station, robot, "", "", "vs0", "vr0")
        _veth("vs1", "vs0", station)
        _veth("vr1", "vr0", robot)
        _address(station, "vs0", "10.77.1.1/24", multicast_route=True)
        _address(None, "vs1", "10.77.1.2/24", multicast_route=False)
        _address(None, "vr1", "10.77.2.2/24", multicast_route=False)
        _address(robot, "vr0", "10.77.2.1/24", multicast_route=True)
        return TwoHosts(station, robot, "vs1", "vr1", "vs0", "vr0")
    except BaseException:
        station.close()
        robot.close()
        raise


def netem_available() -> bool:
    """Whether this kernel has ``sch_netem`` (tried on a throw-away veth in a private namespace)."""
    probe = ("import subprocess, sys\n"
             "subprocess.run(['ip', 'link', 'add', 'na', 'type', 'veth', 'peer', 'name', 'nb'], check=True)\n"
             "r = subprocess.run(['tc', 'qdisc', 'add', 'dev', 'na', 'root', 'netem', 'delay', '1ms'],"
             " capture_output=True)\n"
             "sys.exit(r.returncode)\n")
    if shutil.which("tc") is None:
        return False
    proc = subprocess.run([*unshare_command(), sys.executable, "-c", probe], capture_output=True,
                          timeout=30)
    return proc.returncode == 0


def netem_args(*, delay: float, jitter: float, loss: float, reorder: float = 0.0,
               seed: int | None = None) -> list[str]:
    """``tc qdisc … netem`` arguments for the relay's impairment (delay/jitter [s], loss/reorder
    probabilities). netem's jitter is uniform in ±jitter like the relay's."""
    args = ["netem", "delay", f"{delay * 1e3:g}ms", f"{jitter * 1e3:g}ms", "loss", f"{loss * 100:g}%"]
    if reorder > 0:
        args += ["reorder", f"{reorder * 100:g}%"]
    if seed is not None:
        args += ["seed", str(seed)]
    return args


def apply_netem(ns: Namespace, dev: str, netem: list[str]) -> None:
    """``tc qdisc replace dev DEV root netem …`` inside `ns`."""
    cmd = ns.command(["tc", "qdisc", "replace", "dev", dev, "root", *netem])
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: {proc.stderr.strip()}")


def set_link(ns: Namespace | None, dev: str, up: bool) -> None:
    """Cuts (``up=False``) or restores a link."""
    _ip("link", "set", dev, "up" if up else "down", ns=ns)
