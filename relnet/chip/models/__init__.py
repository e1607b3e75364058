"""Alternative neuron equations shipped with relnet, each a model file as a user would
write one (``--model NAME`` or ``--model FILE``; :func:`relnet.chip.model.load_model`)."""
