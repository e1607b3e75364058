"""relnet: the DYNAP-SE neuromorphic processor in Brian2, and the spiking relational
network that controls the yaw of a humanoid robot head in closed loop."""

__version__ = "0.1.0"
