"""The sharded envelope on a real one-node Slurm cluster (Debian's slurm-wlm and munge,
installed by scripts/setup.sh cluster): an sbatch array of 4 shards and a dependent merge job,
compared byte for byte with a one-process run (scripts/slurm/test_cluster.sh)."""
import os
import shutil
import subprocess
import tempfile


from conftest import ROOT, require_boomsim


def test_sharded_envelope_on_a_slurm_cluster_equals_one_process():
    require_boomsim()
    for tool in ("sbatch", "slurmctld", "slurmd", "munged"):
        assert shutil.which(tool), f"{tool} is missing: scripts/setup.sh cluster installs slurm-wlm and munge"
    work = tempfile.mkdtemp(prefix="boomsim-slurm-")
    os.chmod(work, 0o755)  # munged (as the munge user) must reach its socket inside
    try:
        p = subprocess.run(["bash", str(ROOT / "scripts" / "slurm" / "test_cluster.sh"), os.path.join(work, "w"), "4",
                            "--poses", "400", "--seed", "5"], capture_output=True, text=True, timeout=600)
        assert p.returncode == 0, p.stdout + p.stderr
        assert "test_cluster: 4 shards COMPLETED, merged results equal the one-process run" in p.stdout, p.stdout
    finally:
        shutil.rmtree(work, ignore_errors=True)
