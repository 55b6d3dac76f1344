"""ODG-PF obstacle avoidance in SUMO.

The pure core (``potential``, ``lidar``, ``bicycle``, ``geometry``, ``controller``)
works on numpy arrays and never imports SUMO; only ``odgpf_sumo.sumo`` talks to
libsumo.
"""

__version__ = "0.1.0"
