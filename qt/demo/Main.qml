// The demo's window: each .seam of seamFiles as a 160 x 160 icon; a click plays it to its mesh, the next back.
import QtQuick
import Seamless

Window {
    id: window
    width: 520
    height: 360
    visible: true
    color: "white"
    title: "seamless"

    GridView {
        id: grid
        objectName: "grid"
        anchors.fill: parent
        anchors.margins: 10
        cellWidth: 170
        cellHeight: 170
        model: seamFiles
        delegate: SeamlessTransition {
            objectName: "icon" + index
            width: 160
            height: 160
            source: modelData
            duration: 0.8
            easing: "ease-in-out"
            crossfade: true
            TapHandler { onTapped: parent.reverse() }
            Text {
                anchors.centerIn: parent
                visible: parent.status === SeamlessTransition.Error
                width: parent.width
                wrapMode: Text.Wrap
                text: parent.errorString
            }
        }
    }
}
