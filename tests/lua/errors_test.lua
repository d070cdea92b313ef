-- setState to a state that has no function: a clear error with this file and line.
unknownState = Behavior("unknownState")
function unknownState.init()
  unknownState.setState("nowhere")
end
