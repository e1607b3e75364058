"""Brian2's Cython code, compiled without the checks Python semantics add to every step.

Brian2 writes its Cython code for Python semantics (``cdivision=False``), and under
Cython 3 every call to one of its small helpers (``_clip``, ``_timestep``) is followed
by a ``PyErr_Occurred()`` check, since a ``cdef`` function without ``noexcept`` may now
raise. In the neuron's update, run for every neuron at every step, that is one zero test
per division and one C-API call per helper. :class:`FastCythonCodeObject` compiles the
same code with C division and exception-free helpers, which is what Brian2's C++ targets
do already: 17-20 % less wall time for the whole network (``relnet bench``), the same
numbers to the last bit (tests/test_codegen.py).

What changes for a model: a division by zero gives inf or nan, as in numpy and in C++
standalone, instead of raising ZeroDivisionError. Code with an integer floor division
``//`` keeps Python's division, whose rounding of negative numbers C does not share.
"""
from brian2 import prefs
from brian2.codegen.runtime.cython_rt import CythonCodeObject
from brian2.devices.device import RuntimeDevice, auto_target, get_device

#: The directive lines of Brian2's Cython templates this changes, and what they become.
PYTHON_DIVISION = "#cython: cdivision=False"
C_DIVISION = "#cython: cdivision=True"
LANGUAGE_LEVEL = "#cython: language_level=3"
NO_EXCEPTIONS = "#cython: legacy_implicit_noexcept=True"


def fast_directives(code):
    """Return Brian2's Cython ``code`` with C division and exception-free ``cdef`` helpers.

    Code that does not carry Brian2's directive lines (another Brian2 version, another
    template) is returned as it is: it runs as Brian2 wrote it, only not faster.
    """
    if LANGUAGE_LEVEL not in code or NO_EXCEPTIONS in code:
        return code
    code = code.replace(LANGUAGE_LEVEL, f"{LANGUAGE_LEVEL}\n{NO_EXCEPTIONS}", 1)
    if "//" not in code:
        code = code.replace(PYTHON_DIVISION, C_DIVISION, 1)
    return code


class FastCythonCodeObject(CythonCodeObject):
    """Brian2's Cython code object, its code compiled with :func:`fast_directives`."""

    def __init__(self, owner, code, *args, **kwds):
        for block in code:
            text = fast_directives(code[block])
            setattr(code, block, text)
            code._templates[block] = text
        super().__init__(owner, code, *args, **kwds)


def code_object_class():
    """The code object class for a group built now: :class:`FastCythonCodeObject` where
    Brian2 would use Cython (runtime device, target ``cython``, or ``auto`` with a working
    compiler), otherwise ``None``, i.e. Brian2's own choice (numpy, or C++ standalone)."""
    if not isinstance(get_device(), RuntimeDevice):
        return None
    target = prefs.codegen.target
    if target == "cython" or (target == "auto" and auto_target() is CythonCodeObject):
        return FastCythonCodeObject
    return None
