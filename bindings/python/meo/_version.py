"""The binding's version: the libmeo C ABI version (MEO_VERSION_STRING) it was written for."""
__version__ = "0.1.0"
