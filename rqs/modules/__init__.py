"""Built-in plugins: one file per reconstruction algorithm or metric.

`BUILTIN` maps each name a user may give to `load_module` onto the plugin
files it installs and the init name the dissertation used for it (Sec. 5.2.3:
`load_module march.so InstallMarch`, `load_module rqs.so InstallRQS`).
Importing this package imports no plugin (and so no numpy).
"""

# name -> (plugin modules in rqs.modules, the dissertation's init function)
BUILTIN = {
    "march": (("march",), "InstallMarch"),
    "track": (("track",), "InstallTrack"),
    "rawcon": (("rawcon",), "InstallRawcon"),
    "tricon": (("tricon",), "InstallTricon"),
    "splcon": (("splcon",), "InstallSplcon"),
    "gsap": (("gsap",), "InstallGsap"),
    "vp": (("vp",), "InstallVp"),
    "pdp": (("pdp",), "InstallPdp"),
    "ivp": (("ivp",), "InstallIvp"),
    # pdpImage and ivpImage come with pdp and ivp; their names load them too.
    "pdpImage": (("pdp",), "InstallPdp"),
    "ivpImage": (("ivp",), "InstallIvp"),
    "rqs": (("gsap", "vp", "pdp", "ivp"), "InstallRQS"),
    # Chapter 6's studies (issue 13).
    "sweep": (("sweep",), "InstallSweep"),
}
