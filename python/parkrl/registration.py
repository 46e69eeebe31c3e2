"""Gymnasium ids, when gymnasium can be imported: parkrl/<Tier>-v0 for every
shipped tier in full control (parkrl/BayNormal-v0), and the paper's scene in
its own mode with each of its rewards (parkrl/RarlapMar-v0)."""
from ._source import shipped_dir, tier_names
from .spaces import _gym


def _camel(name):
    return "".join(part.capitalize() for part in name.split("_"))


def register():
    if _gym is None:
        return
    known = set(_gym.envs.registry.keys())
    for tier in tier_names():
        gid = f"parkrl/{_camel(tier)}-v0"
        if gid not in known:
            _gym.register(id=gid, entry_point="parkrl.env:Env", kwargs={"spec": tier})
    for reward in ("gor", "dpr", "mar"):
        gid = f"parkrl/Rarlap{reward.capitalize()}-v0"
        if gid not in known:
            _gym.register(id=gid, entry_point="parkrl.env:Env",
                          kwargs={"spec": "rarlap", "run": shipped_dir("scenarios", "runs", "rarlap_ppo.yaml"),
                                  "env": {"reward": reward}})
