"""The closed loop as one compiled program (Brian2's cpp_standalone device): its Brian2
objects (:mod:`~relnet.control.compiled.models`), the program built once per structure
and run with new arguments (:mod:`~relnet.control.compiled.program`), the edits and
``make`` that build it (:mod:`~relnet.chip.program_build`), the cache of
programs (:mod:`~relnet.control.compiled.cache`) and this process's runner
(:mod:`~relnet.control.compiled.runner`)."""
