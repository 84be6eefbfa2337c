# Command-line tools on the same core and VTK classes as the plugin.
