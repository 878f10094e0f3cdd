"""Client-server test: Segment Tree Probe on a pvserver of several MPI ranks,
with this pvpython as the client.

usage: pvpython MPIProbeServer.py <plugin> <mpirun> <pvserver> [ranks=2] [mpirun options...]

Starts `mpirun -np <ranks> pvserver --server-port=<free port>` in the
background, connects, loads the plugin on the server and probes between the
distributed meshes of MPIMeshes.py (the source spread by RedistributeDataSet,
the input in angular sectors). On the client, from each rank's piece: every
point is found, f = 2x - 3y + 1 is exact, and some points lie in no source
cell of their own rank. The server is ended in every case (SIGTERM to mpirun
and its pvservers, SIGKILL after 20 s); each wait has a bound.
"""
import os
import queue
import signal
import socket
import subprocess
import sys
import threading
import time
import traceback

from paraview.simple import *  # noqa: F401,F403

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import MPIMeshes  # noqa: E402

plugin, mpirun, pvserver = sys.argv[1:4]
ranks = int(sys.argv[4]) if len(sys.argv) > 4 else 2
mpirun_options = sys.argv[5:]
STARTUP_SECONDS = 120


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def start_server():
    """A pvserver listening on a free port: (process, port, output lines)."""
    for attempt in range(3):  # another program may take the port first
        port = free_port()
        command = [mpirun] + mpirun_options + ["-np", str(ranks), pvserver,
                                               "--server-port=%d" % port, "--timeout=10"]
        print("starting:", " ".join(command), flush=True)
        # pvpython is an MPI singleton: its MPI variables would make the
        # server's mpirun join this process's job instead of starting its own.
        environment = {k: v for k, v in os.environ.items()
                       if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "ORTE_", "PRTE_"))}
        process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                   text=True, start_new_session=True, env=environment)
        lines = queue.Queue()
        output = []

        def read(stream=process.stdout):
            for line in stream:
                lines.put(line)
            lines.put(None)
        threading.Thread(target=read, daemon=True).start()
        deadline = time.monotonic() + STARTUP_SECONDS
        while time.monotonic() < deadline:
            try:
                line = lines.get(timeout=1.0)
            except queue.Empty:
                continue
            if line is None:
                break
            output.append(line)
            if "Accepting connection" in line:
                return process, port, output
        stop_server(process)
        print("server did not start (attempt %d):\n%s" % (attempt + 1, "".join(output)), flush=True)
    raise RuntimeError("pvserver did not start in %d s on any of 3 ports" % STARTUP_SECONDS)


def children(pid):
    """Pids of the processes whose parent is pid (Linux /proc)."""
    found = []
    for entry in os.listdir("/proc"):
        try:
            with open("/proc/%s/stat" % entry) as stat:
                fields = stat.read().rsplit(")", 1)[1].split()
            if int(fields[1]) == pid:
                found.append(int(entry))
        except (OSError, ValueError, IndexError):
            continue
    return found


def alive(pid):
    try:
        with open("/proc/%d/stat" % pid) as stat:
            return stat.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def stop_server(process):
    """SIGTERM to mpirun and the pvservers it started (each in a process
    group of its own), SIGKILL to those left after 20 s."""
    pids = [process.pid] + children(process.pid)
    for pid in pids:
        if alive(pid):
            os.kill(pid, signal.SIGTERM)
    deadline = time.monotonic() + 20
    while any(alive(pid) for pid in pids) and time.monotonic() < deadline:
        process.poll()  # reaps mpirun once it ends
        time.sleep(0.2)
    for pid in pids:
        if alive(pid):
            os.kill(pid, signal.SIGKILL)
    try:
        process.wait(timeout=20)
    except subprocess.TimeoutExpired:
        print("mpirun (pid %d) did not end after SIGKILL" % process.pid, flush=True)


def pieces(proxy):
    proxy.UpdatePipeline()
    data = FetchData(proxy)
    assert sorted(data.keys()) == list(range(ranks)), "pieces of ranks %s" % sorted(data.keys())
    return [data[r] for r in range(ranks)]


def run(port):
    connection = Connect("localhost", port)
    assert connection is not None, "could not connect to localhost:%d" % port
    try:
        LoadPlugin(plugin, remote=True, ns=globals())
        whole_source = MPIMeshes.programmable("first", 27, 1)
        source = RedistributeDataSet(Input=whole_source)
        target = MPIMeshes.programmable("sectors", 41, 2)
        probe = SegmentTreeProbe(Input=target, Source=source)
        mesh = pieces(whole_source)[0]
        source_pieces, target_pieces = pieces(source), pieces(target)
        probe_pieces = pieces(probe)
        assert all(p.GetNumberOfCells() > 0 for p in source_pieces), "a source piece is empty"
        total = sum(p.GetNumberOfPoints() for p in target_pieces)
        found = sum(MPIMeshes.check_probe(p, mesh, "probe rank %d" % r)
                    for r, p in enumerate(probe_pieces))
        assert found == total, "probe: %d of %d points found" % (found, total)
        misses = [MPIMeshes.local_misses(t, s) for t, s in zip(target_pieces, source_pieces)]
        assert sum(misses) > 0, "no point needs another rank: the test does not test the exchange"
        print("pvserver probe test passed on %d ranks: %d input points, all found; %s of them "
              "in no source cell of their own rank" % (ranks, total, "+".join(map(str, misses))),
              flush=True)
    finally:
        Disconnect()


server = None
status = 1
try:
    server, port, _ = start_server()
    run(port)
    status = 0
except Exception:  # noqa: BLE001
    traceback.print_exc()
finally:
    if server is not None:
        stop_server(server)
sys.stdout.flush()
os._exit(status)
