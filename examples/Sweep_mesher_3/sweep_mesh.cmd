data/toothed_prism.off -o toothed_prism.vtu --report toothed_prism.json
