"""The networks shipped with odgpf-sumo: one folder each (see ``odgpf_sumo.sumo.network.bundled_networks``).

In a source checkout this is the repository's ``networks/`` folder; an installed
package holds it as ``odgpf_sumo.networks`` (pyproject.toml's package-dir).
"""
