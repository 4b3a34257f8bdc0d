"""Skeletonization: a drawing's silhouette becomes a tree of rigid bones, each with its body part and role."""
