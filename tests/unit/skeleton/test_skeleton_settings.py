"""Tests of the skeletonization's settings (doodlewalk.skeleton.settings)."""

import pytest

from doodlewalk.settings import SkeletonSettings


def test_settings_from_a_config_dict():
    s = SkeletonSettings(**{"working_size": 200, "max_bones": 12, "character_height_m": 1.5})
    assert s.working_size == 200 and s.max_bones == 12
    with pytest.raises(TypeError):
        SkeletonSettings(**{"no_such_key": 1})
    with pytest.raises(ValueError):
        SkeletonSettings(min_bone_length=0.3, max_bone_length=0.2)
