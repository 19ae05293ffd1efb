"""A private one-node Slurm cluster in a folder, for tests: munged with its own key and
socket, slurmctld and slurmd with a generated slurm.conf (free ports on 127.0.0.1, the folder's
own state, spool, log and tmp folders; this host's name, CPUs and topology as `slurmd -C`
reports them; ProctrackType=proctrack/linuxproc and TaskPlugin=task/none, so no cgroups),
run as the current user (SlurmUser=root as root).

Every process of the cluster (daemons, clients, job steps and their tasks) carries
SLURM_CONF=<its slurm.conf> in its environment; `Cluster.stop` cancels the jobs, stops the
daemons and kills whatever still carries it, and `start_watchdog` does the same from outside
the caller's process tree once the caller has ended, however it ended.

  python3 tests/slurm_cluster.py    a cluster to try things by hand, until Ctrl-C: it prints
                                    the SLURM_CONF to export (processes started with that
                                    SLURM_CONF are stopped with the cluster)
"""
import os
import pwd
import random
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PROGRAMS = ("srun", "sbatch", "scancel", "scontrol", "squeue", "sinfo", "slurmctld", "slurmd",
            "munged", "mungekey")


def find_program(name):
    return shutil.which(name, path=os.environ.get("PATH", "") + ":/usr/sbin:/sbin")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def tail(path, lines=25):
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:])
    except OSError as e:
        return str(e)


def cluster_processes(conf):
    """The live processes whose environment has SLURM_CONF=conf: the daemons, the clients, the
    job steps (slurmstepd) and their tasks, as (pid, command line)."""
    marker = ("SLURM_CONF=" + conf).encode()
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) == os.getpid():
            continue
        try:
            with open(f"/proc/{entry}/environ", "rb") as f:
                if marker not in f.read().split(b"\0"):
                    continue
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                found.append((int(entry), f.read().replace(b"\0", b" ").decode(errors="replace").strip()))
        except OSError:  # ended meanwhile, or not ours to read
            pass
    return found


def kill_cluster_processes(conf, seconds=10):
    """SIGKILL to every process of the cluster until none is left (a step may still fork);
    returns the ones killed."""
    killed = {}
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        left = cluster_processes(conf)
        if not left:
            break
        for pid, command in left:
            try:
                os.kill(pid, signal.SIGKILL)
                killed[pid] = command
            except OSError:
                pass
        time.sleep(0.1)
    return [f"{pid} {command}" for pid, command in killed.items()]


def stop_on_sigterm(*_):
    """SIGTERM (ctest's timeout, a CI job cancelled) stops like Ctrl-C does: as
    KeyboardInterrupt, which unittest passes on where it would record SystemExit as one test's
    error."""
    raise KeyboardInterrupt


def start_watchdog(conf):
    """A process outside this script's tree and session that waits for the script to end,
    however it ends (SIGKILL included), then kills what is left of the cluster."""
    sys.stdout.flush()
    read_end, write_end = os.pipe()
    if os.fork() == 0:
        try:
            os.setsid()
            if os.fork() == 0:
                os.close(write_end)
                os.read(read_end, 1)  # end of file once the script, the only writer, has ended
                kill_cluster_processes(conf)
        finally:
            os._exit(0)
    os.wait()
    os.close(read_end)
    return write_end  # held open for as long as this script lives (Popen closes it in children)


class Cluster:
    """munged, slurmctld and slurmd in `root`, one node (this host), one partition."""

    def __init__(self, root):
        self.root = root
        self.daemons = []  # (name, Popen)
        self.conf = os.path.join(root, "slurm.conf")
        self.env = {k: v for k, v in os.environ.items()
                    if not re.match(r"(SLURM|SBATCH|SRUN|SALLOC|PMIX|PMI|OMPI)_", k)}
        self.env["SLURM_CONF"] = self.conf
        # Open MPI names a job's session folder and shared memory after its PMIx namespace,
        # slurm.pmix.JOB.STEP: two clusters at once need their own job ids and folders.
        self.env["TMPDIR"] = self.path("tmp")

    def path(self, *parts):
        return os.path.join(self.root, *parts)

    def run(self, args, timeout=60, env=None, **kwargs):
        """A client command, output captured (stdout and stderr together); `env` adds variables."""
        return subprocess.run(args, env=dict(self.env, **(env or {})), cwd=SOURCE, timeout=timeout,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kwargs)

    def start_daemon(self, name, args):
        log = open(self.path("log", name + ".out"), "w")
        process = subprocess.Popen(args, env=self.env, stdin=subprocess.DEVNULL, stdout=log,
                                   stderr=subprocess.STDOUT)
        log.close()
        self.daemons.append((name, process))

    def write_conf(self):
        user = pwd.getpwuid(os.geteuid()).pw_name  # root in CI; otherwise daemons and jobs run as you
        # The node as slurmd sees it: this host's name, CPUs and topology.
        node = subprocess.run([find_program("slurmd"), "-C"], stdout=subprocess.PIPE, text=True,
                              timeout=30, check=True).stdout.splitlines()[0]
        cpus = int(re.search(r"\bCPUs=(\d+)", node).group(1))
        overrides = ""
        if cpus < 2:  # two ranks need two CPUs: declare them (slurmd then trusts the file)
            node, overrides = re.sub(r" CPUs=.*", " CPUs=2", node), "SlurmdParameters=config_overrides\n"
        self.node_name = re.match(r"NodeName=(\S+)", node).group(1)
        p = self.path
        with open(self.conf, "w") as f:
            f.write(f"""ClusterName=unthrottled-test
FirstJobId={random.randrange(10**6, 6 * 10**7)}
SlurmctldHost={self.node_name}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
SlurmUser={user}
SlurmdUser={user}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={p("run", "munge.socket")}
StateSaveLocation={p("state")}
SlurmdSpoolDir={p("spool")}
SlurmctldPidFile={p("run", "slurmctld.pid")}
SlurmdPidFile={p("run", "slurmd.pid")}
SlurmctldLogFile={p("log", "slurmctld.log")}
SlurmdLogFile={p("log", "slurmd.log")}
PlugStackConfig={p("plugstack.conf")}
TmpFS={p("tmp")}
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
KillWait=5
{overrides}{node} NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes={self.node_name} Default=YES MaxTime=INFINITE State=UP
""")
        open(self.path("plugstack.conf"), "w").close()

    def start(self):
        for d in ("state", "spool", "log", "run", "key", "tmp"):
            os.makedirs(self.path(d))
        os.chmod(self.root, 0o755)  # munged wants its socket's folders searchable by all
        os.chmod(self.path("run"), 0o755)
        os.chmod(self.path("key"), 0o700)
        key = self.path("key", "munge.key")
        subprocess.run([find_program("mungekey"), "--create", "--keyfile=" + key], check=True,
                       timeout=30, stdout=subprocess.DEVNULL)
        self.start_daemon("munged", [find_program("munged"), "--foreground", "--key-file=" + key,
                                     "--socket=" + self.path("run", "munge.socket"),
                                     "--pid-file=" + self.path("run", "munged.pid"),
                                     "--seed-file=" + self.path("key", "munged.seed")])
        self.wait_for(lambda: os.path.exists(self.path("run", "munge.socket")), 20, "munged's socket")
        self.write_conf()
        self.start_daemon("slurmctld", [find_program("slurmctld"), "-D", "-f", self.conf])
        self.start_daemon("slurmd", [find_program("slurmd"), "-D", "-f", self.conf])
        self.wait_for(lambda: self.run(["sinfo", "-h", "-o", "%T"], timeout=20).stdout.strip() == "idle",
                      60, "the node to be idle")

    def wait_for(self, ready, seconds, what):
        deadline = time.monotonic() + seconds
        while not ready():
            for name, process in self.daemons:
                if process.poll() is not None:
                    raise RuntimeError(f"{name} ended (exit {process.returncode}) while waiting for {what}:\n"
                                       + tail(self.path("log", name + ".out")))
            if time.monotonic() > deadline:
                raise RuntimeError(f"no {what} after {seconds} s")
            time.sleep(0.2)

    def stop(self):
        """Cancels every job, stops the daemons, kills what is left; returns what it killed."""
        if any(p.poll() is None for n, p in self.daemons if n == "slurmctld"):
            try:
                jobs = self.run(["squeue", "-h", "-o", "%i"], timeout=20).stdout.split()
                if jobs:
                    self.run(["scancel"] + jobs, timeout=20)
                    deadline = time.monotonic() + 15
                    while (self.run(["squeue", "-h", "-o", "%i"], timeout=20).stdout.strip()
                           and time.monotonic() < deadline):
                        time.sleep(0.2)
            except (subprocess.SubprocessError, OSError):
                pass
        for _, process in reversed(self.daemons):
            if process.poll() is None:
                process.terminate()
                try:
                    process.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait(timeout=15)
        return kill_cluster_processes(self.conf)

    def logs(self):
        return "".join(f"--- {name} (last lines) ---\n{tail(self.path('log', name + '.log'))}"
                       for name in ("slurmctld", "slurmd"))


def main():
    root = tempfile.mkdtemp(prefix="unthrottled_slurm_")
    cluster = Cluster(root)
    start_watchdog(cluster.conf)
    signal.signal(signal.SIGTERM, stop_on_sigterm)
    try:
        cluster.start()
        print(f"one-node cluster up (node {cluster.node_name}, logs in {root}/log); in another shell:\n"
              f"  export SLURM_CONF={cluster.conf}\nCtrl-C stops it.", flush=True)
        while True:
            time.sleep(3600)
    except KeyboardInterrupt:
        pass
    finally:
        cluster.stop()
        print("cluster stopped; its folder is kept:", root)


if __name__ == "__main__":
    main()
