name: panda
urdf: panda.urdf        # written from the published modified-DH parameters (see the file)
base: panda_link0
tip: panda_link8        # the flange
