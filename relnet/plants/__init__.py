"""Plants beyond relnet's own rotor, each named by ``--plant``:

- ``gym:ENV_ID``: any gymnasium environment with a position in its observation and a
  velocity in its action (:mod:`relnet.plants.gym_plant`); the head itself is
  ``relnet/HeadYaw-v0`` (:mod:`relnet.plants.head_env`), registered on import of this
  package, and so is the iCub's, ``relnet/iCubHead-v0`` (:mod:`relnet.plants.icub_env`);
- ``tcp://HOST:PORT``: a plant in another process, spoken to over ZeroMQ
  (:mod:`relnet.plants.remote`; ``relnet plant serve`` serves one);
- ``icub``: the iCub's own model in MuJoCo (:mod:`relnet.plants.icub`), with
  ``pip install 'relnet[icub]'``;
- ``yarp:/BOARD:AXIS``: an axis of a YARP control board, as the iCub's
  (:mod:`relnet.plants.yarp_plant`).

The core does not import this package: the plants are found by their entry points
(``relnet.plants`` in setup.cfg), as another package's would be. gymnasium and pyzmq
come with ``pip install 'relnet[plants]'``.
"""

from relnet.lazy import exports

try:
    from relnet.plants.head_env import register_head
    from relnet.plants.icub_env import register_icub_head
except ImportError:         # without gymnasium: the gym plant says so when it is named
    pass
else:
    register_head()
    register_icub_head()

_EXPORTS = {
    "Gym": "relnet.plants.gym_plant",
    "GymPlant": "relnet.plants.gym_plant",
    "HeadYawEnv": "relnet.plants.head_env",
    "ICub": "relnet.plants.icub",
    "ICubHead": "relnet.plants.icub",
    "ICubHeadEnv": "relnet.plants.icub_env",
    "Remote": "relnet.plants.remote",
    "RemotePlant": "relnet.plants.remote",
    "Yarp": "relnet.plants.yarp_plant",
    "YarpJoint": "relnet.plants.yarp_plant",
}

__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = exports(__name__, _EXPORTS)
