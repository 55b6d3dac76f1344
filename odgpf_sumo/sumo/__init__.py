"""The only code that talks to SUMO (libsumo, sumolib and SUMO's binaries and tools)."""
