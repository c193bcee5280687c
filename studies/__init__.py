"""The published studies of mdo_rotor, one package each, installed with the library and
registered as ``mdo_rotor.studies`` entry points (``mdo-rotor study list``)."""
