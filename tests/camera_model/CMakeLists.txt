# Tests of camera_model: image effects on synthetic images, the renderer, the filters.
