"""Real volumes that installable packages ship, found without importing them.

    sample_path('mni152')      the MNI ICBM152 2009a T1 template (1 mm, 197x233x189),
                               in nilearn's wheel
    sample_path('anatomical')  a 2 mm T1 brain (33x41x25) among nibabel's test images

    python3 -m rqs.objects.formats.samples NAME    prints the path (for scripts),
                                                    or what to install, exit 1
"""

import importlib.util
import os
import sys

from rqs.errors import InputError, MissingExtraError

# name -> (package, path inside it, what it is, the rqs extra that installs the package)
SAMPLES = {
    'mni152': ('nilearn', ('datasets', 'data', 'mni_icbm152_t1_tal_nlin_sym_09a_converted.nii.gz'),
               'the MNI152 T1 template', 'demo'),
    'anatomical': ('nibabel', ('tests', 'data', 'anatomical.nii'), "nibabel's T1 sample image",
                   'nifti'),
}


def sample_path(name):
    """The file of sample `name`; MissingExtraError says what to install when absent."""
    if name not in SAMPLES:
        raise InputError(f'unknown sample "{name}": must be {", ".join(SAMPLES)}')
    package, parts, what, extra = SAMPLES[name]
    spec = importlib.util.find_spec(package)
    path = (os.path.join(spec.submodule_search_locations[0], *parts)
            if spec and spec.submodule_search_locations else None)
    if path is None or not os.path.isfile(path):
        raise MissingExtraError(package, extra, what)
    return path


if __name__ == '__main__':
    try:
        print(sample_path(sys.argv[1] if len(sys.argv) > 1 else 'mni152'))
    except (InputError, MissingExtraError) as err:
        print(err, file=sys.stderr)
        sys.exit(1)
