about: 'Face to each compass heading and take a picture: four photos, ending facing west.'
program: four_compass_photos.ig
tags: [face, photo, run]
traces:
  - input: []
    ends: terminated
    vertex: 9
    actions: ['Face(1.5708)', 'Photo()', 'Face(0)', 'Photo()', 'Face(-1.5708)', 'Photo()', 'Face(3.1416)', 'Photo()']
run:
  world: office
  status: terminated
  vertex: 9
  photos: 4
  near: {point: [1.5, 5.25], within: 0.1}
