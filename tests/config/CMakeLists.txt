# Placeholder so the tree configures; replaced by the owner of this folder.
